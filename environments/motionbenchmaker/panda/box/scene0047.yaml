robot_model_name: panda
allowed_collision_matrix:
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
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.4018948690357635, 0.9156858163380749]
          position: [0.4269560018095357, 0.3371315009756371, -0.3736300134635238]
    - id: base
      primitive_poses:
        - position: [0.3422886726696795, 0.415005160383319, -0.4836300134635239]
          orientation: [0, 0, 0.4018948690357635, 0.9156858163380749]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.4018948690357635, 0.9156858163380749]
          position: [0.5792250326395879, 0.6726117622478867, -0.1236300134635237]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
    - id: side_cap
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [-0.1538899595834846, 0.3506261565506496, 0.3712645500134197, 0.8458970460908619]
          position: [0.4099847755182248, 0.4886070466303384, 0.4263699865364763]
    - id: side_front
      primitive_poses:
        - orientation: [0, 0, 0.4018948690357635, 0.9156858163380749]
          position: [0.105352312699771, 0.1573985585187513, -0.2236300134635238]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
    - primitive_poses:
        - orientation: [0, 0, 0.4018948690357635, 0.9156858163380749]
          position: [0.5998952745342473, 0.1780688004134105, -0.1236300134635237]
      id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.4018948690357635, 0.9156858163380749]
          position: [0.08468207080511174, 0.6519415203532275, -0.1236300134635237]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]