name: ""
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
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
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.6873906477771683, 0.7262878887524455]
          position: [-0.1142624090421596, 0.9241340545916089, 0.2641878056479787]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
      primitive_poses:
        - position: [-0.3902537524887329, 0.8952247075625547, 0.3141878056479786]
          orientation: [0, 0, 0.7474368929072903, 0.6643328165318159]
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.1750415346398435, 0.9845610499867077]
          position: [-0.1129526873666833, 1.388914305808843, 0.3141878056479786]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.1996352613562509, 0.9798702783650606]
          position: [0.1261767921881976, 1.207555755355067, 0.3641878056479786]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - primitive_poses:
        - orientation: [0, 0, 0.7980439932639647, 0.6025991908518503]
          position: [-0.3646476519902106, 0.7815780206245002, 0.3641878056479786]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - position: [0.07873645714573752, 0.6966707337625816, 0.3641878056479786]
          orientation: [0, 0, 0.5036373840519017, 0.863915149413041]
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.5971093829707413, 0.802159824952796]
          position: [-0.2902370398586056, 1.12373524192985, 0.3641878056479786]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.6873906477771684, 0.7262878887524455]
          position: [-0.8884680064690182, 1.651673199043534, -0.1858121943520214]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.6873906477771684, 0.7262878887524455]
          position: [-0.9379573816962908, 0.7530348948634741, -0.1858121943520214]
    - primitive_poses:
        - orientation: [0, 0, 0.6873906477771684, 0.7262878887524455]
          position: [0.8089599014266505, 1.558193268058686, -0.1858121943520214]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.6873906477771684, 0.7262878887524455]
          position: [0.7594705261993779, 0.6595549638786258, -0.1858121943520214]
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
      primitive_poses:
        - position: [-0.06449874013482013, 1.15561408146108, 0.1641878056479786]
          orientation: [0, 0, 0.6873906477771684, 0.7262878887524455]