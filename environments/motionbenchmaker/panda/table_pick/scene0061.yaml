fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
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
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.6678893955095465, 0.744260542663584]
          position: [0.08842658507292107, -0.9100816999384354, 0.2810017222414367]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, -0.8279848878877322, 0.5607504127769674]
          position: [0.4718882791319543, -0.6557323635355655, 0.3310017222414366]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - position: [0.08810176753010834, -1.366760173573973, 0.3310017222414366]
          orientation: [-0, -0, -0.9560087205348102, 0.2933382454801881]
      id: Object1
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, -0.8539890377574939, 0.5202909987593766]
          position: [-0.1516582631591518, -1.077854937073225, 0.3810017222414366]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitive_poses:
        - orientation: [-0, -0, -0.9274810388094535, 0.3738701949192219]
          position: [0.3213906787311696, -0.5815485898612066, 0.3810017222414366]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
      primitive_poses:
        - orientation: [0, 0, -0.8085246270900677, 0.5884623415214157]
          position: [-0.1682018748050463, -0.7226831779648547, 0.3810017222414366]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [-0, -0, -0.9970318822186711, 0.07698977749996275]
          position: [0.3793959560802442, -1.144667746084942, 0.3810017222414366]
      id: Object5
    - primitive_poses:
        - position: [1.043295467163021, -1.443967713641476, -0.1689982777585634]
          orientation: [0, 0, -0.6678893955095465, 0.744260542663584]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, -0.6678893955095465, 0.744260542663584]
          position: [0.9462327075044142, -0.5492170105473374, -0.1689982777585634]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, -0.6678893955095465, 0.744260542663584]
          position: [-0.6467891942370189, -1.627308481885511, -0.1689982777585634]
    - primitive_poses:
        - orientation: [0, 0, -0.6678893955095465, 0.744260542663584]
          position: [-0.7438519538956255, -0.7325577787913722, -0.1689982777585634]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
    - id: table_top
      primitive_poses:
        - position: [0.1497217566336977, -1.088262746216424, 0.1810017222414366]
          orientation: [0, 0, -0.6678893955095465, 0.744260542663584]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box