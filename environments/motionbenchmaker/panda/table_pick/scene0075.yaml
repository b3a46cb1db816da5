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
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.8216644033732744, 0.4446718107615867, 0.316796459000342]
          orientation: [0, 0, 0.1175812811204259, 0.9930632619979854]
    - primitive_poses:
        - position: [0.607459480368497, 0.728810180757165, 0.366796459000342]
          orientation: [0, 0, -0.06006033476760283, 0.9981947486275429]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - position: [1.31988664080749, 0.5642003219186389, 0.366796459000342]
          orientation: [0, 0, -0.458198184584854, 0.8888500568955059]
    - primitive_poses:
        - orientation: [0, 0, 0.7754995068682906, 0.6313481724429383]
          position: [1.196011457183131, 0.2036502842744565, 0.416796459000342]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
    - primitive_poses:
        - orientation: [0, 0, -0.5592441698444763, 0.8290029906429546]
          position: [0.5162215684279743, 0.5633735255922225, 0.416796459000342]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
    - primitive_poses:
        - position: [0.7826679572118441, 0.09637657784784598, 0.416796459000342]
          orientation: [0, 0, -0.1358261397996066, 0.9907326883408752]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.4800343621811649, 0.8772496857368046]
          position: [0.9518173035734011, 0.6188932611862007, 0.416796459000342]
    - primitive_poses:
        - orientation: [0, 0, 0.1175812811204259, 0.9930632619979854]
          position: [1.28266560489249, 1.392943241158922, -0.1332035409996581]
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.1175812811204259, 0.9930632619979854]
          position: [0.4075512486983462, 1.182765070116087, -0.1332035409996581]
      id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.1175812811204259, 0.9930632619979854]
          position: [1.679668816862287, -0.2600505427633484, -0.1332035409996581]
    - primitive_poses:
        - position: [0.804554460668144, -0.4702287138061825, -0.1332035409996581]
          orientation: [0, 0, 0.1175812811204259, 0.9930632619979854]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1175812811204259, 0.9930632619979854]
          position: [1.043610032780317, 0.4613572636763695, 0.2167964590003419]
      id: table_top
name: ""
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]