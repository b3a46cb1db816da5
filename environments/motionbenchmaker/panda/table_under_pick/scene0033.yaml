world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.5213693895666169, 0.8533310961302963]
          position: [0.3091674163012205, 0.8299936285861657, 0.2992131486588911]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9028623450234242, 0.4299297453524277]
          position: [-0.001538247139523552, 1.028843375434099, 0.3492131486588911]
      id: Cube
    - primitive_poses:
        - orientation: [0, 0, 0.6583556851474057, 0.7527069760764078]
          position: [0.4534049727551314, 1.303514284554638, 0.3492131486588911]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.2519716290873205, 0.9677346217507575]
          position: [0.5259903227312169, 1.014314038385838, 0.3992131486588911]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.09735567791680133, 0.7039387460424501, 0.3992131486588911]
          orientation: [0, 0, 0.9597236324597916, 0.2809458120317557]
      id: Object3
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.7702431831177141, 0.6377502950690743]
          position: [0.4877198463238008, 0.571605725523587, 0.3992131486588911]
    - primitive_poses:
        - orientation: [0, 0, 0.8420235686554012, 0.5394407380137527]
          position: [0.2312906671778701, 1.128910583698119, 0.3992131486588911]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - primitive_poses:
        - position: [-0.1468270105461267, 1.846039536974747, -0.1507868513411089]
          orientation: [0, 0, 0.521369389566617, 0.8533310961302963]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - id: table_leg_left_front
      primitive_poses:
        - position: [-0.5575401378674064, 1.04521825413695, -0.1507868513411089]
          orientation: [0, 0, 0.521369389566617, 0.8533310961302963]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.365835412591933, 1.070248074256774, -0.1507868513411089]
          orientation: [0, 0, 0.521369389566617, 0.8533310961302963]
      id: table_leg_right_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.521369389566617, 0.8533310961302963]
          position: [0.9551222852706539, 0.2694267914189776, -0.1507868513411089]
      id: table_leg_right_front
    - primitive_poses:
        - position: [0.4041476373622636, 1.057733164196862, 0.1992131486588911]
          orientation: [0, 0, 0.521369389566617, 0.8533310961302963]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
robot_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
name: ""
robot_model_name: panda