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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - position: [0.3538745383353961, 1.083093694363123, 0.03845418992601846]
          orientation: [0, 0, 0.6647564612430669, 0.7470601362913127]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6647564612430669, 0.7470601362913127]
          position: [0.3642256176463096, 0.8805187010927679, 0.03845418992601846]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.008161446311090254, 0.7208106916105705, 0.03845418992601846]
          orientation: [0, 0, 0.6647564612430669, 0.7470601362913127]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_bottom
      primitive_poses:
        - position: [0.1202192993534567, 1.211111070689937, -0.04154581007398161]
          orientation: [0, 0, 0.6647564612430669, 0.7470601362913127]
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6647564612430669, 0.7470601362913127]
          position: [0.1202192993534567, 1.211111070689937, 0.2584541899260184]
      id: shelf_top
    - primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      id: side_left
      primitive_poses:
        - orientation: [0, 0, 0.6647564612430669, 0.7470601362913127]
          position: [0.616832351890233, 1.153012223454342, 0.1084541899260183]
    - primitive_poses:
        - position: [-0.3763937531833196, 1.269209917925532, 0.1084541899260183]
          orientation: [0, 0, 0.6647564612430669, 0.7470601362913127]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
robot_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]