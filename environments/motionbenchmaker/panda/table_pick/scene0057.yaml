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
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.5900429317365016, 0.807371871387525]
          position: [0.1102123133253123, 0.8580231278466681, 0.2059268941567915]
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [-0.3629940650120072, 0.8068753645464687, 0.2559268941567915]
          orientation: [0, 0, 0.2451586712282389, 0.9694829683504524]
      id: Cube
    - primitive_poses:
        - orientation: [0, 0, 0.4687101315003311, 0.8833520321077789]
          position: [0.2866800792394779, 1.308630712275095, 0.2559268941567915]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - id: Object2
      primitive_poses:
        - position: [0.3186860950096298, 0.8892544966553491, 0.3059268941567915]
          orientation: [0, 0, 0.6850194376169632, 0.7285247903036243]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - orientation: [0, 0, 0.9480118881030796, 0.3182349132562831]
          position: [-0.2448055577899825, 0.7033504819296683, 0.3059268941567915]
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.8043807204166143, 0.5941141781021969]
          position: [0.2484052718859535, 0.6429367098954897, 0.3059268941567915]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.94774684655443, 0.319023376645245]
          position: [-0.04414421049312467, 1.09564500147726, 0.3059268941567915]
      id: Object5
    - id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, 0.5900429317365016, 0.807371871387525]
          position: [-0.5049929614705657, 1.716628098745325, -0.2440731058432085]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.5900429317365016, 0.807371871387525]
          position: [-0.7783217711445953, 0.8591367799541795, -0.2440731058432085]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.114712862912709, 1.200340347138825, -0.2440731058432085]
          orientation: [0, 0, 0.5900429317365016, 0.807371871387525]
      id: table_leg_right_back
    - primitive_poses:
        - orientation: [0, 0, 0.5900429317365016, 0.807371871387525]
          position: [0.8413840532386798, 0.3428490283476793, -0.2440731058432085]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
    - primitive_poses:
        - position: [0.168195545884057, 1.029738563546503, 0.1059268941567914]
          orientation: [0, 0, 0.5900429317365016, 0.807371871387525]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]