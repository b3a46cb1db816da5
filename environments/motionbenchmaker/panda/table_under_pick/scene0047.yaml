robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.08635632054285448, 0.99626431528099]
          position: [0.8347199724642435, -0.02930825736583548, 0.3927642655320305]
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - orientation: [0, 0, 0.2833260066048187, 0.9590236566328103]
          position: [0.825971366745167, 0.3532455589203846, 0.4427642655320304]
    - id: Object1
      primitive_poses:
        - position: [1.369195884292679, -0.1556681136600447, 0.4427642655320304]
          orientation: [0, 0, 0.3282751120739194, 0.9445821567194966]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.06594679922727624, 0.9978231404771476]
          position: [1.033667735926113, -0.2204866875565306, 0.4927642655320305]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.1927362147797255, 0.9812506058659957]
          position: [0.7163604629302316, 0.265821486494126, 0.4927642655320305]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.07806458647482065, 0.9969483037442389]
          position: [0.6070010294213897, -0.2351199952892191, 0.4927642655320305]
      id: Object4
    - id: Object5
      primitive_poses:
        - position: [0.9982563793878132, 0.200786979599613, 0.4927642655320305]
          orientation: [0, 0, 0.1980959964313056, 0.9801826239012239]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.08635632054285448, 0.99626431528099]
          position: [1.644506684555887, 0.7397981759354564, -0.05723573446796956]
      id: table_leg_left_back
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.08635632054285448, 0.99626431528099]
          position: [0.7579300299317472, 0.8946588729359192, -0.05723573446796956]
    - id: table_leg_right_back
      primitive_poses:
        - position: [1.351992034666124, -0.9348466161323628, -0.05723573446796956]
          orientation: [0, 0, -0.08635632054285448, 0.99626431528099]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, -0.08635632054285448, 0.99626431528099]
          position: [0.4654153800419844, -0.7799859191319, -0.05723573446796956]
    - primitive_poses:
        - position: [1.054961032298936, -0.0200938715982218, 0.2927642655320304]
          orientation: [0, 0, -0.08635632054285448, 0.99626431528099]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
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
name: ""
robot_model_name: panda