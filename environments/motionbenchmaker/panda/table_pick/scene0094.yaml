world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.2202017524990099, 0.8630054426552232, 0.2609021593142565]
          orientation: [0, 0, 0.5654368124961148, 0.8247916167579746]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [-0.2480361547753825, 0.9372283135344517, 0.3109021593142564]
          orientation: [0, 0, 0.6174271966669962, 0.7866280295132729]
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
      primitive_poses:
        - position: [0.2827803959761026, 1.360277141932641, 0.3109021593142564]
          orientation: [0, 0, 0.8116455788519967, 0.5841501984335942]
    - id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - position: [0.5319261381375406, 1.000311803209799, 0.3609021593142565]
          orientation: [0, 0, 0.5673618635015735, 0.8234685882558133]
    - primitive_poses:
        - position: [-0.01224015454105193, 0.6874950057389643, 0.3609021593142565]
          orientation: [0, 0, 0.7574184739492281, 0.6529297476148738]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
    - primitive_poses:
        - orientation: [0, 0, 0.7922713080105158, 0.6101689720915892]
          position: [0.3555324500754513, 0.6174329186074099, 0.3609021593142565]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.08666548782261319, 1.081374707371869, 0.3609021593142565]
          orientation: [0, 0, -0.06191194729356701, 0.998081615291214]
    - primitive_poses:
        - position: [-0.3967792026968107, 1.757021668393115, -0.1890978406857436]
          orientation: [0, 0, 0.5654368124961148, 0.8247916167579746]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.5654368124961148, 0.8247916167579746]
          position: [-0.7212853826304313, 0.9175600914374518, -0.1890978406857436]
      id: table_leg_left_front
    - primitive_poses:
        - orientation: [0, 0, 0.5654368124961148, 0.8247916167579746]
          position: [1.188870442663886, 1.14406555074072, -0.1890978406857436]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.8643642627302657, 0.3046039737850573, -0.1890978406857436]
          orientation: [0, 0, 0.5654368124961148, 0.8247916167579746]
      id: table_leg_right_front
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - position: [0.2337925300167275, 1.030812821089086, 0.1609021593142564]
          orientation: [0, 0, 0.5654368124961148, 0.8247916167579746]
robot_model_name: panda
name: ""
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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