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
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.5807826890250908, -0.682951121964126, 0.346984529825924]
          orientation: [0, 0, -0.4023357955069276, 0.9154921668992082]
      id: Can1
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [0.8045601829768467, -0.3676853007705556, 0.3969845298259239]
          orientation: [0, 0, 0.1679243893864781, 0.9857998779920693]
    - id: Object1
      primitive_poses:
        - position: [0.9386880748129824, -1.117294268064538, 0.3969845298259239]
          orientation: [0, 0, -0.01030257461308261, 0.9999469270698029]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitive_poses:
        - orientation: [0, 0, -0.7208083853746021, 0.6931343820455447]
          position: [0.7179714275750753, -0.9944196276426834, 0.446984529825924]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.193897559445948, 0.9810217818381533]
          position: [0.6534962260390251, -0.5428349799683759, 0.446984529825924]
      id: Object3
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.3705334813716391, -0.7109610114005016, 0.446984529825924]
          orientation: [0, 0, -0.7637189333341403, 0.6455489066422178]
      id: Object4
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, -0.4967935276922971, 0.8678687636060205]
          position: [0.8629514818266014, -0.6480166330710359, 0.446984529825924]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.686300172567817, -0.6177567300092294, -0.1030154701740761]
          orientation: [0, 0, -0.4023357955069276, 0.9154921668992082]
    - primitive_poses:
        - orientation: [0, 0, -0.4023357955069276, 0.9154921668992082]
          position: [1.077673538790963, 0.04524675464032778, -0.1030154701740761]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
    - primitive_poses:
        - position: [0.4339602571186539, -1.767384816032175, -0.1030154701740761]
          orientation: [0, 0, -0.4023357955069276, 0.9154921668992082]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [-0.1746663766582, -1.104381331382618, -0.1030154701740761]
          orientation: [0, 0, -0.4023357955069276, 0.9154921668992082]
      id: table_leg_right_front
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.7558168979548086, -0.8610690306959239, 0.2469845298259239]
          orientation: [0, 0, -0.4023357955069276, 0.9154921668992082]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
name: ""