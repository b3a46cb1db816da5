name: ""
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.04734786568512736, 0.9388479276018604, 0.3616300410145218]
          orientation: [0, 0, 0.639027287581454, 0.7691840649196324]
    - id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.390652110925429, 0.9205383904159056]
          position: [-0.5011211898077786, 0.8970951478313054, 0.4116300410145217]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [0.1675673855840485, 1.387234091168209, 0.4116300410145217]
          orientation: [0, 0, 0.8128396721966066, 0.5824874825292924]
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.1618048374212885, 0.9994630467363804, 0.4616300410145218]
          orientation: [0, 0, 0.9635158010036202, 0.267651454724894]
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [-0.3281289005666354, 0.7766717589476989, 0.4616300410145218]
          orientation: [0, 0, 0.9320330321238496, 0.3623733254946107]
    - primitive_poses:
        - position: [0.2516672801253015, 0.6749085983469335, 0.4616300410145218]
          orientation: [0, 0, 0.7463109221335824, 0.6655974815938845]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.6332947143140165, 0.7739107214801509]
          position: [-0.07497983342414405, 1.22851934275622, 0.4616300410145218]
    - primitive_poses:
        - orientation: [0, 0, 0.6390272875814541, 0.7691840649196325]
          position: [-0.719792245601599, 1.718056705151623, -0.08836995898547828]
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6390272875814541, 0.7691840649196325]
          position: [-0.8847516719089201, 0.8333034131699775, -0.08836995898547828]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.6390272875814541, 0.7691840649196325]
          position: [0.9514084170303985, 1.406466677682239, -0.08836995898547828]
    - id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6390272875814541, 0.7691840649196325]
          position: [0.7864489907230776, 0.5217133857005937, -0.08836995898547828]
    - primitive_poses:
        - position: [0.03332837256073917, 1.119885045426108, 0.2616300410145217]
          orientation: [0, 0, 0.6390272875814541, 0.7691840649196325]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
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
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]