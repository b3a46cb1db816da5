robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
robot_model_name: panda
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
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8611425004000045, -0.186814474849582, 0.3754013819818532]
          orientation: [0, 0, -0.1926165721428739, 0.9812740983720751]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, -0.4379029697567626, 0.8990222405915261]
          position: [1.020486811474675, 0.2621992097063111, 0.4254013819818532]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [1.462558527539064, -0.3660080291335746, 0.4254013819818532]
          orientation: [0, 0, -0.4073302851900231, 0.9132809199622066]
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - position: [1.045641156090899, -0.3848952979367748, 0.4754013819818532]
          orientation: [0, 0, -0.05463396755297607, 0.9985064494480845]
      id: Object2
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [0.8010250472802901, 0.1007093905155177, 0.4754013819818532]
          orientation: [0, 0, -0.3624534120727803, 0.9320018905972237]
      id: Object3
    - primitive_poses:
        - position: [0.6497481706951572, -0.3247354661867239, 0.4754013819818532]
          orientation: [0, 0, -0.6921485037485561, 0.7217551168912038]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - position: [1.120339453839426, -0.006797418546717671, 0.4754013819818532]
          orientation: [0, 0, -0.637056862830942, 0.7708168093133403]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.803589583303971, 0.3342574264579408, -0.07459861801814685]
          orientation: [0, 0, -0.1926165721428739, 0.9812740983720751]
      id: table_leg_left_back
    - id: table_leg_left_front
      primitive_poses:
        - position: [0.9703716422592982, 0.6744748021477739, -0.07459861801814685]
          orientation: [0, 0, -0.1926165721428739, 0.9812740983720751]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.1926165721428739, 0.9812740983720751]
          position: [1.160956762556508, -1.239598684404218, -0.07459861801814685]
      id: table_leg_right_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.1926165721428739, 0.9812740983720751]
          position: [0.3277388215118359, -0.899381308714385, -0.07459861801814685]
      id: table_leg_right_front
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.1926165721428739, 0.9812740983720751]
          position: [1.065664202407903, -0.2825619411282222, 0.2754013819818532]