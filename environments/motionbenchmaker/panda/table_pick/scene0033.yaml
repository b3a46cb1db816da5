name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.4498560551379009, 0.8931010747142597]
          position: [0.4512816806740562, 0.7653281055594431, 0.2801742260118654]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitive_poses:
        - position: [0.05973922641229001, 0.9434417789920011, 0.3301742260118653]
          orientation: [0, 0, -0.07104322563743695, 0.9974732377818606]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.4724043147905402, 0.8813819622429768]
          position: [0.7823198580820715, 1.087391735251935, 0.3301742260118653]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.2243685248492732, 0.9745043689265641]
          position: [0.6430443927159017, 0.8636829231920097, 0.3801742260118653]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - id: Object3
      primitive_poses:
        - position: [0.1813776385819869, 0.7388920369878051, 0.3801742260118653]
          orientation: [0, 0, -0.04851457358208246, 0.9988224747922669]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.6786110526646881, 0.7344978142930881]
          position: [0.5192202761332492, 0.3807799967732688, 0.3801742260118653]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - orientation: [0, 0, 0.9084069963017041, 0.4180869874441391]
          position: [0.4802868693203437, 1.093982519410224, 0.3801742260118653]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
    - id: table_leg_left_back
      primitive_poses:
        - position: [0.1591774652776963, 1.821292001137331, -0.1698257739881347]
          orientation: [0, 0, 0.449856055137901, 0.8931010747142597]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.449856055137901, 0.8931010747142597]
          position: [-0.376555688102682, 1.098111533778653, -0.1698257739881347]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
    - id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.449856055137901, 0.8931010747142597]
          position: [1.525185014732977, 0.809351600307728, -0.1698257739881347]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [0.9894518613525985, 0.08617113294904978, -0.1698257739881347]
          orientation: [0, 0, 0.449856055137901, 0.8931010747142597]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
      primitive_poses:
        - orientation: [0, 0, 0.449856055137901, 0.8931010747142597]
          position: [0.5743146633151475, 0.9537315670431907, 0.1801742260118653]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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