robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.7874059627894551, -0.435478741722645, 0.3331522848843428]
          orientation: [0, 0, -0.2886280245252158, 0.9574413107123964]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - id: Cube
      primitive_poses:
        - position: [0.9456338888635978, -0.07359054086926875, 0.3831522848843427]
          orientation: [0, 0, -0.858553596706869, 0.5127238258377496]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
      primitive_poses:
        - position: [1.237879188204935, -0.7822321967376779, 0.3831522848843427]
          orientation: [0, 0, 0.2393166922840568, 0.9709415640470945]
    - id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.5361986305392878, 0.8440918365958721]
          position: [0.741285020905363, -0.6961740466115534, 0.4331522848843428]
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.8629808501327575, 0.5052366300102786]
          position: [0.744535350610608, -0.09819998396292706, 0.4331522848843428]
      id: Object3
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.5311464340645056, -0.5708100240001215, 0.4331522848843428]
          orientation: [0, 0, -0.1805064749563054, 0.98357379616318]
      id: Object4
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [1.11763482474851, -0.3646812413325349, 0.4331522848843428]
          orientation: [0, 0, -0.4175290707054764, 0.9086635654167174]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, -0.2886280245252158, 0.9574413107123964]
          position: [1.781156085933188, -0.1192987439045801, -0.1168477151156573]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.2886280245252158, 0.9574413107123964]
          position: [1.03110713170758, 0.3781211654929741, -0.1168477151156573]
    - primitive_poses:
        - position: [0.8415851459600302, -1.536057879664063, -0.1168477151156573]
          orientation: [0, 0, -0.2886280245252158, 0.9574413107123964]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.09153619173442165, -1.038637970266509, -0.1168477151156573]
          orientation: [0, 0, -0.2886280245252158, 0.9574413107123964]
      id: table_leg_right_front
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
      primitive_poses:
        - orientation: [0, 0, -0.2886280245252158, 0.9574413107123964]
          position: [0.9363461388338049, -0.5789683570855445, 0.2331522848843427]
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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