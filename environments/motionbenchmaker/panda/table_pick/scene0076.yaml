robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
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
name: ""
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.1581656477135097, 0.9874125925282531]
          position: [0.8830311375892632, -0.2444573063638751, 0.2473056372381782]
    - primitive_poses:
        - orientation: [0, 0, 0.3087896728105601, 0.9511303475158109]
          position: [0.9017006996400476, 0.175299938028836, 0.2973056372381781]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - position: [1.234306736192578, -0.4072250165022295, 0.2973056372381781]
          orientation: [0, 0, -0.7246555129936011, 0.6891113026848281]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - orientation: [0, 0, 0.31770974063244, 0.9481880197024574]
          position: [1.046575231806091, -0.5669632151486013, 0.3473056372381781]
      id: Object2
    - primitive_poses:
        - orientation: [0, 0, 0.3770944125652057, 0.9261748236764497]
          position: [0.7853780081105468, 0.0634962647297409, 0.3473056372381781]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitive_poses:
        - position: [0.6007696509705247, -0.3411973273015039, 0.3473056372381781]
          orientation: [0, 0, -0.1362473832962752, 0.990674846024122]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.5944975586870368, 0.8040974149412204]
          position: [1.130744967783097, -0.09384009516370528, 0.3473056372381781]
      id: Object5
    - primitive_poses:
        - position: [1.732512091312692, 0.3555280967619996, -0.2026943627618219]
          orientation: [0, 0, -0.1581656477135097, 0.9874125925282531]
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [0.8775415611226327, 0.6366426508258721, -0.2026943627618219]
          orientation: [0, 0, -0.1581656477135097, 0.9874125925282531]
      id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_back
      primitive_poses:
        - position: [1.201517933636488, -1.259416238041445, -0.2026943627618219]
          orientation: [0, 0, -0.1581656477135097, 0.9874125925282531]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [0.3465474034464291, -0.9783016839775721, -0.2026943627618219]
          orientation: [0, 0, -0.1581656477135097, 0.9874125925282531]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - position: [1.039529747379561, -0.3113867936077862, 0.1473056372381781]
          orientation: [0, 0, -0.1581656477135097, 0.9874125925282531]
      id: table_top
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]