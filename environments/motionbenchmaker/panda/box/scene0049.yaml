name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - position: [0.6253237953943969, 0.00289761632365715, -0.3753239668294456]
          orientation: [0, 0, 0.02859560551256397, 0.9995910620575645]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.02859560551256397, 0.9995910620575645]
          position: [0.6244554375652529, 0.01806240047372397, -0.4853239668294457]
    - primitive_poses:
        - orientation: [0, 0, 0.02859560551256397, 0.9995910620575645]
          position: [0.9738830415070117, 0.03807113865286204, -0.1253239668294455]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [0.7242918958343268, 0.02377918281062057, 0.4246760331705545]
          orientation: [-0.0109495714318317, 0.3827543967135406, 0.02641619844128587, 0.9234074740556433]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      id: side_front
      primitive_poses:
        - orientation: [0, 0, 0.02859560551256397, 0.9995910620575645]
          position: [0.275027833623494, -0.001946337705414105, -0.2253239668294456]
    - id: side_left
      primitive_poses:
        - orientation: [0, 0, 0.02859560551256397, 0.9995910620575645]
          position: [0.644464175744391, -0.3313652034680349, -0.1253239668294455]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - id: side_right
      primitive_poses:
        - position: [0.6044466993861148, 0.3674900044154829, -0.1253239668294455]
          orientation: [0, 0, 0.02859560551256397, 0.9995910620575645]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]