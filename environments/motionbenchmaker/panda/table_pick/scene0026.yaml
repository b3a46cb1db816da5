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
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - position: [0.4663382791886236, -0.7756020610629238, 0.269210244405287]
          orientation: [0, 0, -0.5750777287894692, 0.8180987751184727]
      id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [0.7495117773862443, -0.5578978194965347, 0.3192102444052869]
          orientation: [0, 0, -0.7652708928102055, 0.6437083661235655]
      id: Cube
    - primitive_poses:
        - orientation: [0, 0, -0.1596685235666035, 0.9871706856375247]
          position: [0.5222923337492383, -1.306621746910181, 0.3192102444052869]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.3718517071454417, -0.9758468738329393, 0.3692102444052869]
          orientation: [0, 0, -0.7259264703116084, 0.6877723167596447]
      id: Object2
    - primitive_poses:
        - position: [0.5448982117145686, -0.5803393887764295, 0.3692102444052869]
          orientation: [-0, -0, -0.9594519063160082, 0.2818723815250047]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitive_poses:
        - position: [0.1159483545127016, -0.7878243093807378, 0.3692102444052869]
          orientation: [0, 0, -0.09058627702943135, 0.9958886114490652]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - orientation: [0, 0, -0.2492411827243182, 0.9684414452274246]
          position: [0.7361623428272521, -0.8752783397692493, 0.3692102444052869]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.5750777287894694, 0.8180987751184727]
          position: [1.454075863863086, -1.151874278564565, -0.1807897555947131]
    - id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, -0.5750777287894694, 0.8180987751184727]
          position: [1.149361773332464, -0.3050275846275241, -0.1807897555947131]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [-0.1455234469068798, -1.727445338455739, -0.1807897555947131]
          orientation: [0, 0, -0.5750777287894694, 0.8180987751184727]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [-0.4502375374375015, -0.8805986445186983, -0.1807897555947131]
          orientation: [0, 0, -0.5750777287894694, 0.8180987751184727]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.5750777287894694, 0.8180987751184727]
          position: [0.5019191632127923, -1.016236461541632, 0.1692102444052869]
name: ""
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
robot_model_name: panda