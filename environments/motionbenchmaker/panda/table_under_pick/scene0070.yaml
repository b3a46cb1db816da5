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
robot_model_name: panda
name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.2243738178561363, 0.9745031502569201]
          position: [0.851910042167604, -0.3259587542807829, 0.3085194239273806]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.2416608698886311, 0.9703607700049863]
          position: [1.049467828790251, 0.1104923314856007, 0.3585194239273806]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [1.264053547071828, -0.4692215956453127, 0.3585194239273806]
          orientation: [0, 0, 0.2283593904223212, 0.973576904412767]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [1.073958129265146, -0.5240622941330219, 0.4085194239273806]
          orientation: [0, 0, -0.7651792467753922, 0.6438173035141596]
      id: Object2
    - primitive_poses:
        - orientation: [0, 0, -0.7890932075659163, 0.6142734812551603]
          position: [0.7473982828226141, 0.0352981057921552, 0.4085194239273806]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.6297282736338096, -0.4290092985585957, 0.4085194239273806]
          orientation: [0, 0, -0.202091377783027, 0.9793666703670071]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
      primitive_poses:
        - position: [1.043137516883543, -0.2758221611240301, 0.4085194239273806]
          orientation: [0, 0, 0.1892209623987596, 0.981934533148156]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.828498859701167, 0.1734758036518484, -0.1414805760726194]
          orientation: [0, 0, -0.2243738178561363, 0.9745031502569201]
      id: table_leg_left_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.019117357951976, 0.5670511898566076, -0.1414805760726194]
          orientation: [0, 0, -0.2243738178561363, 0.9745031502569201]
      id: table_leg_left_front
    - primitive_poses:
        - position: [1.085078685758844, -1.3553559218744, -0.1414805760726194]
          orientation: [0, 0, -0.2243738178561363, 0.9745031502569201]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.2243738178561363, 0.9745031502569201]
          position: [0.2756971840096534, -0.9617805356696411, -0.1414805760726194]
    - primitive_poses:
        - position: [1.05209802185541, -0.3941523660088963, 0.2085194239273806]
          orientation: [0, 0, -0.2243738178561363, 0.9745031502569201]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []