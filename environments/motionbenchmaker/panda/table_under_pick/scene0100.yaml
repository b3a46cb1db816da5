world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.5434985821003155, 0.8394100852711662]
          position: [0.5177136959116185, -0.7319710339848191, 0.2901285835573579]
      id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.590731302690536, 0.806868346151677]
          position: [0.8871923848501984, -0.5861159804166433, 0.3401285835573579]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, -0.4790219067033607, 0.8778029465080855]
          position: [0.7289962201790138, -1.188387668509982, 0.3401285835573579]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.780365707283621, 0.6253234066431017]
          position: [0.3851207992025353, -0.9565794832296561, 0.3901285835573579]
      id: Object2
    - id: Object3
      primitive_poses:
        - orientation: [-0, -0, -0.873058750894142, 0.4876150300053934]
          position: [0.6624581590918834, -0.441468727855779, 0.3901285835573579]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.2060085798934932, 0.9785501852282622]
          position: [0.2278040086352671, -0.6190653677685969, 0.3901285835573579]
      id: Object4
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.8618554139964698, -0.8724644087469651, 0.3901285835573579]
          orientation: [0, 0, 0.01460469727889033, 0.9998933457211284]
      id: Object5
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - position: [1.594835359988324, -0.9859748568486537, -0.1598714164426421]
          orientation: [0, 0, -0.5434985821003155, 0.8394100852711662]
    - primitive_poses:
        - position: [1.22653863572942, -0.1647821127866028, -0.1598714164426421]
          orientation: [0, 0, -0.5434985821003155, 0.8394100852711662]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.04369351009333897, -1.681646447115472, -0.1598714164426421]
          orientation: [0, 0, -0.5434985821003155, 0.8394100852711662]
      id: table_leg_right_back
    - id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [-0.3246032141655649, -0.8604537030534212, -0.1598714164426421]
          orientation: [0, 0, -0.5434985821003155, 0.8394100852711662]
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.5434985821003155, 0.8394100852711662]
          position: [0.6351160729113796, -0.9232142799510374, 0.1901285835573578]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
robot_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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