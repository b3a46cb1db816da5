fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""
robot_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.4524783089556529, 0.8917754089032915]
          position: [0.4931504928684217, 1.03959624582684, 0.6843282022701564]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6211155209043542, 0.6981332876488578, 0.6843282022701564]
          orientation: [0, 0, 0.4524783089556529, 0.8917754089032915]
      id: Can2
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4194263902324701, 0.5978912046275097, 0.6843282022701564]
          orientation: [0, 0, 0.4524783089556529, 0.8917754089032915]
    - primitive_poses:
        - orientation: [0, 0, 0.4524783089556529, 0.8917754089032915]
          position: [0.6498579205093326, 1.048840240353549, 0.6043282022701564]
      id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.6498579205093326, 1.048840240353549, 0.9043282022701564]
          orientation: [0, 0, 0.4524783089556529, 0.8917754089032915]
    - id: side_left
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      primitive_poses:
        - position: [1.05336694949813, 0.7535768604289157, 0.7543282022701563]
          orientation: [0, 0, 0.4524783089556529, 0.8917754089032915]
    - primitive_poses:
        - orientation: [0, 0, 0.4524783089556529, 0.8917754089032915]
          position: [0.2463488915205353, 1.344103620278181, 0.7543282022701563]
      id: side_right
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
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