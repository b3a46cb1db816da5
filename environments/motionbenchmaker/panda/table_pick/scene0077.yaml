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
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [0.8278754821649689, -0.05112603521943355, 0.2180654053073875]
          orientation: [0, 0, -0.1329409462470424, 0.9911239603656754]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - id: Cube
      primitive_poses:
        - position: [0.8856562383091081, 0.2555223219542442, 0.2680654053073875]
          orientation: [0, 0, -0.2207986867971197, 0.9753194040460116]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitive_poses:
        - orientation: [0, 0, -0.106950079110323, 0.9942643916877922]
          position: [1.401437586802252, -0.2398824763687554, 0.2680654053073875]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.5948440230449028, 0.8038411461524939]
          position: [0.9643281171545275, -0.3571688286795469, 0.3180654053073875]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - id: Object3
      primitive_poses:
        - orientation: [0, 0, -0.6734056527023026, 0.7392731747524631]
          position: [0.6209080769163777, 0.196996797298213, 0.3180654053073875]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.1380940875716053, 0.9904191148083551]
          position: [0.5420242040527047, -0.2612439458732065, 0.3180654053073875]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [1.024050941107256, 0.01591115897910905, 0.3180654053073875]
          orientation: [0, 0, -0.08285709935754437, 0.9965614386910894]
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1329409462470424, 0.9911239603656754]
          position: [1.699432370107653, 0.5895651951430754, -0.2319345946926125]
    - primitive_poses:
        - orientation: [0, 0, -0.1329409462470424, 0.9911239603656754]
          position: [0.8312443014479598, 0.8267349179935077, -0.2319345946926125]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1329409462470424, 0.9911239603656754]
          position: [1.251445115834615, -1.050345601214124, -0.2319345946926125]
      id: table_leg_right_back
    - primitive_poses:
        - position: [0.3832570471749212, -0.8131758783636915, -0.2319345946926125]
          orientation: [0, 0, -0.1329409462470424, 0.9911239603656754]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [1.041344708641287, -0.1118053416103081, 0.1180654053073875]
          orientation: [0, 0, -0.1329409462470424, 0.9911239603656754]
      id: table_top
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]