robot_model_name: panda
name: ""
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.4319342963503042, 0.9019050746261312]
          position: [0.6543136563454894, -0.6402756572739748, 0.307046802124831]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.4198955946744059, 0.9075724156082681]
          position: [0.9100364698932549, -0.3262346222297329, 0.3570468021248309]
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
      primitive_poses:
        - position: [0.9284637274694542, -0.9817759888489379, 0.3570468021248309]
          orientation: [0, 0, -0.1152406096782486, 0.9933376072015926]
    - id: Object2
      primitive_poses:
        - position: [0.5759394931824811, -1.005211977537752, 0.407046802124831]
          orientation: [0, 0, -0.4266432857987646, 0.9044199835711468]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - id: Object3
      primitive_poses:
        - orientation: [0, 0, -0.818973962751587, 0.5738306791510558]
          position: [0.7819490064887635, -0.3720707167577824, 0.407046802124831]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.3113442766037496, -0.6494604062149048, 0.407046802124831]
          orientation: [0, 0, -0.6242268693314916, 0.7812431219566702]
    - id: Object5
      primitive_poses:
        - position: [0.9174523874810707, -0.6872717016645695, 0.407046802124831]
          orientation: [0, 0, -0.5186779190080604, 0.8549697166177688]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - position: [1.709815131248718, -0.6042693997275699, -0.1429531978751691]
          orientation: [0, 0, -0.4319342963503043, 0.9019050746261312]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.4319342963503043, 0.9019050746261312]
          position: [1.145636156703256, 0.09694532108256249, -0.1429531978751691]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.3852984363851349, -1.669940796091219, -0.1429531978751691]
          orientation: [0, 0, -0.4319342963503043, 0.9019050746261312]
    - id: table_leg_right_front
      primitive_poses:
        - position: [-0.1788805381603265, -0.9687260752810867, -0.1429531978751691]
          orientation: [0, 0, -0.4319342963503043, 0.9019050746261312]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.4319342963503043, 0.9019050746261312]
          position: [0.7654672965441957, -0.7864977375043283, 0.2070468021248309]
      id: table_top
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
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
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