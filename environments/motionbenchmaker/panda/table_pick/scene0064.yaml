robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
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
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.2173246872165492, 0.9760993701085096]
          position: [0.849345840801512, -0.349435358756431, 0.2452548472968725]
    - id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.2143784099105436, 0.9767506833190479]
          position: [0.9838540406651803, -0.0551086049845948, 0.2952548472968725]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - position: [1.283925728664314, -0.4709316535084849, 0.2952548472968725]
          orientation: [0, 0, -0.5053145637741292, 0.8629352186796884]
    - id: Object2
      primitive_poses:
        - position: [0.9471750698371609, -0.6842240745778467, 0.3452548472968725]
          orientation: [0, 0, 0.05869768423091344, 0.9982758045079165]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
      primitive_poses:
        - position: [0.7905793474876764, -0.05730490061225613, 0.3452548472968725]
          orientation: [0, 0, -0.5126617675149594, 0.8585906545778598]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.0287698143319929, 0.9995860632198224]
          position: [0.5853739816007498, -0.5514503223934308, 0.3452548472968725]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [1.193206318057856, -0.2944877705042235, 0.3452548472968725]
          orientation: [0, 0, -0.4005645610068004, 0.9162685373106672]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, -0.2173246872165492, 0.9760993701085096]
          position: [1.794870884317359, 0.1201548391690152, -0.2047451527031275]
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.2173246872165492, 0.9760993701085096]
          position: [0.9798849197301462, 0.5019897217109999, -0.2047451527031275]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - position: [1.07362721729361, -1.419263093940164, -0.2047451527031275]
          orientation: [0, 0, -0.2173246872165492, 0.9760993701085096]
    - id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, -0.2173246872165492, 0.9760993701085096]
          position: [0.2586412527063976, -1.037428211398179, -0.2047451527031275]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.2173246872165492, 0.9760993701085096]
          position: [1.026756068511878, -0.4586366861145817, 0.1452548472968724]