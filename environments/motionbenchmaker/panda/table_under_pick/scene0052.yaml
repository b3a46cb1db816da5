name: ""
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.1465900790341944, 0.9891973254759379]
          position: [0.8689172036460385, -0.1055448861084984, 0.3539346523799741]
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.5354005906119603, 0.8445982521722171]
          position: [0.875273773875515, 0.2664711248233756, 0.4039346523799741]
      id: Cube
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.3229034387694923, 0.9464319147359924]
          position: [1.327622212577219, -0.352884735108451, 0.4039346523799741]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitive_poses:
        - position: [0.9150689172224139, -0.3045022950638159, 0.4539346523799741]
          orientation: [0, 0, -0.5157669759430499, 0.8567289107568166]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.5598853739604087, 0.8285700742998224]
          position: [0.6315900532220863, 0.08275052223259749, 0.4539346523799741]
    - primitive_poses:
        - orientation: [0, 0, -0.7245805058678987, 0.6891901700664481]
          position: [0.5470408828442094, -0.278660536660375, 0.4539346523799741]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
    - primitive_poses:
        - orientation: [0, 0, 0.3524516406642145, 0.9358300278325671]
          position: [1.134424576578301, -0.02545852390198611, 0.4539346523799741]
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - position: [1.72415922197038, 0.4842204594308558, -0.09606534762002594]
          orientation: [0, 0, -0.1465900790341944, 0.989197325475938]
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.8628387942586319, 0.7452321848503325, -0.09606534762002594]
          orientation: [0, 0, -0.1465900790341944, 0.989197325475938]
      id: table_leg_left_front
    - primitive_poses:
        - orientation: [0, 0, -0.1465900790341944, 0.989197325475938]
          position: [1.231137073955813, -1.142718126246889, -0.09606534762002594]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.1465900790341944, 0.989197325475938]
          position: [0.3698166462440649, -0.8817064008274127, -0.09606534762002594]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [1.046987934107222, -0.1987429706982784, 0.253934652379974]
          orientation: [0, 0, -0.1465900790341944, 0.989197325475938]
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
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