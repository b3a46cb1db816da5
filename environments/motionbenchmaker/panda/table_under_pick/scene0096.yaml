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
name: ""
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.4747618103549428, 0.8801143240673325]
          position: [0.4915050684614301, -0.7981211459484256, 0.3796335112408327]
    - primitive_poses:
        - position: [0.783414464177568, -0.5980912784218603, 0.4296335112408326]
          orientation: [0, 0, -0.8488792416773715, 0.5285868264053231]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
      primitive_poses:
        - position: [0.8355099810209567, -1.170087371837976, 0.4296335112408326]
          orientation: [0, 0, -0.04804839621907365, 0.9988450088080608]
    - primitive_poses:
        - orientation: [0, 0, -0.7076103527733202, 0.706602850721689]
          position: [0.5150069661829361, -1.048645178083397, 0.4796335112408326]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [0.6670047209220498, -0.5547916493735766, 0.4796335112408326]
          orientation: [0, 0, -0.1562702801739694, 0.9877143309349872]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
      primitive_poses:
        - orientation: [-0, -0, -0.9291347816791069, 0.3697412033762512]
          position: [0.2018361392918659, -0.8200458929964427, 0.4796335112408326]
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.74841334229942, -0.7736795656299749, 0.4796335112408326]
          orientation: [0, 0, -0.4978438915280378, 0.8672666600695657]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
      primitive_poses:
        - position: [1.590479028189996, -0.8539193401777008, -0.0703664887591674]
          orientation: [0, 0, -0.4747618103549427, 0.8801143240673325]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.0961968260187, -0.1017989345133583, -0.0703664887591674]
          orientation: [0, 0, -0.4747618103549427, 0.8801143240673325]
    - primitive_poses:
        - orientation: [0, 0, -0.4747618103549427, 0.8801143240673325]
          position: [0.1698071508240159, -1.787563499834592, -0.0703664887591674]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, -0.4747618103549427, 0.8801143240673325]
          position: [-0.3244750513472796, -1.03544309417025, -0.0703664887591674]
    - primitive_poses:
        - position: [0.6330019884213581, -0.9446812171739752, 0.2796335112408326]
          orientation: [0, 0, -0.4747618103549427, 0.8801143240673325]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
robot_model_name: panda