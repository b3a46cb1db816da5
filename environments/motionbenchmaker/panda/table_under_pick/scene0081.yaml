robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.04745559349241951, 0.9988733486515107]
          position: [0.8339499897336441, 0.0412430220649269, 0.2874584193248646]
      id: Can1
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - orientation: [0, 0, -0.700919316479181, 0.7132405707658234]
          position: [0.8253531312678488, 0.5515717803393836, 0.3374584193248645]
    - id: Object1
      primitive_poses:
        - position: [1.290932508835289, 0.009899353355541596, 0.3374584193248645]
          orientation: [0, 0, 0.4901040181868382, 0.8716639555224911]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - id: Object2
      primitive_poses:
        - position: [0.9790764920997073, -0.1886797944342191, 0.3874584193248646]
          orientation: [0, 0, -0.4905962874977738, 0.8713869879068666]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitive_poses:
        - position: [0.730197067761968, 0.353482195480485, 0.3874584193248646]
          orientation: [0, 0, -0.7227737861261365, 0.6910846938609551]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
    - primitive_poses:
        - position: [0.6068392487669969, -0.1439424814821826, 0.3874584193248646]
          orientation: [0, 0, 0.5396715534038165, 0.8418756526035848]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, -0.2139558366358549, 0.9768433344039624]
          position: [1.150440176144269, 0.1778285415143918, 0.3874584193248646]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.04745559349241951, 0.9988733486515107]
          position: [1.605088142424508, 0.8463794771618453, -0.1625415806751355]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.7091418024611998, 0.9317033068130774, -0.1625415806751355]
          orientation: [0, 0, -0.04745559349241951, 0.9988733486515107]
      id: table_leg_left_front
    - primitive_poses:
        - orientation: [0, 0, -0.04745559349241951, 0.9988733486515107]
          position: [1.443920908638847, -0.8459636094355144, -0.1625415806751355]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
    - primitive_poses:
        - orientation: [0, 0, -0.04745559349241951, 0.9988733486515107]
          position: [0.547974568675539, -0.7606397797842821, -0.1625415806751355]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
    - id: table_top
      primitive_poses:
        - position: [1.076531355550024, 0.04286984868878155, 0.1874584193248645]
          orientation: [0, 0, -0.04745559349241951, 0.9988733486515107]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world