robot_model_name: panda
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.551797152238965, 0.8339783587006131]
          position: [0.3053616784708847, 0.8381432467227725, 0.2248607700353512]
      id: Can1
    - id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.1543765513291098, 0.9880120851486235]
          position: [-0.002781106861848515, 1.012831642318627, 0.2748607700353511]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
      primitive_poses:
        - position: [0.4610856803770261, 1.465228081403469, 0.2748607700353511]
          orientation: [0, 0, 0.7641879809943369, 0.6449935888858114]
    - primitive_poses:
        - position: [0.4879324314896801, 1.086472176496931, 0.3248607700353512]
          orientation: [0, 0, 0.7585982102775153, 0.6515587121386305]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - primitive_poses:
        - orientation: [0, 0, 0.7118910075952878, 0.7022899638361394]
          position: [0.06585698149111729, 0.8103831897391475, 0.3248607700353512]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
    - primitive_poses:
        - orientation: [0, 0, 0.3354948821258982, 0.9420420288221379]
          position: [0.4499420749558766, 0.5677578525867144, 0.3248607700353512]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.2388243496457819, 1.233197144617848, 0.3248607700353512]
          orientation: [0, 0, 0.5465335942885942, 0.837437179920972]
    - primitive_poses:
        - position: [-0.2499593550880415, 1.829086098513111, -0.2251392299646489]
          orientation: [0, 0, 0.551797152238965, 0.8339783587006131]
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_left_front
      primitive_poses:
        - position: [-0.601895180093785, 1.000749708465247, -0.2251392299646489]
          orientation: [0, 0, 0.551797152238965, 0.8339783587006131]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.551797152238965, 0.8339783587006131]
          position: [1.314676048335701, 1.164318429057818, -0.2251392299646489]
      id: table_leg_right_back
    - id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.9627402233299579, 0.3359820390099537, -0.2251392299646489]
          orientation: [0, 0, 0.551797152238965, 0.8339783587006131]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.3563904341209583, 1.082534068761532, 0.1248607700353511]
          orientation: [0, 0, 0.551797152238965, 0.8339783587006131]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
name: ""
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