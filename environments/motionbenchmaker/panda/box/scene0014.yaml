allowed_collision_matrix:
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
  entry_values:
    - [false, true, false, false, false, true, true, false, true, true, true]
    - [true, false, false, false, false, true, true, false, true, true, true]
    - [false, false, false, true, true, true, true, false, false, false, false]
    - [false, false, true, false, true, true, true, false, false, false, false]
    - [false, false, true, true, false, true, true, false, true, false, false]
    - [true, true, true, true, true, false, true, true, true, true, true]
    - [true, true, true, true, true, true, false, true, true, true, true]
    - [false, false, false, false, false, true, true, false, true, false, false]
    - [true, true, false, false, true, true, true, true, false, true, true]
    - [true, true, false, false, false, true, true, false, true, false, true]
    - [true, true, false, false, false, true, true, false, true, true, false]
robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.6449017546486673, 0.764265481917815]
          position: [0.1711831470118684, -0.5832489016560751, -0.3914740152387506]
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [0.02222643117364413, -0.6086660719133007, -0.5014740152387507]
          orientation: [0, 0, -0.6449017546486674, 0.764265481917815]
      id: base
    - primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      id: side_back
      primitive_poses:
        - orientation: [0, 0, -0.6449017546486674, 0.764265481917815]
          position: [0.08109763996939309, -0.9536793771276463, -0.1414740152387506]
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: side_cap
      primitive_poses:
        - orientation: [0.2469399651613125, 0.2926456473693345, -0.5957507253500072, 0.7060171753766711]
          position: [0.03904677654385813, -0.7072413019745423, 0.4085259847612495]
    - primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      primitive_poses:
        - position: [-0.03664477762210484, -0.2636527666989549, -0.2414740152387506]
          orientation: [0, 0, -0.6449017546486674, 0.764265481917815]
      id: side_front
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [-0.3227868740407016, -0.6675372807090497, -0.1414740152387506]
          orientation: [0, 0, -0.6449017546486674, 0.764265481917815]
      id: side_left
    - primitive_poses:
        - orientation: [0, 0, -0.6449017546486674, 0.764265481917815]
          position: [0.3672397363879899, -0.5497948631175517, -0.1414740152387506]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
name: ""
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world