robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.9174293491221558, 0.03194223847282261, 0.3088038789509837]
          orientation: [0, 0, -0.03136565489668949, 0.9995079768030377]
    - id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.4648915164884747, 0.8853676512596597]
          position: [0.9238319185881229, 0.4365163866449222, 0.3588038789509836]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, -0.3609996388511826, 0.9325659551738503]
          position: [1.478918640731634, 0.07553407747548779, 0.3588038789509836]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      primitive_poses:
        - position: [1.198382543748648, -0.09846223094520745, 0.4088038789509837]
          orientation: [0, 0, 0.6735047478439679, 0.7391828966038333]
    - id: Object3
      primitive_poses:
        - position: [0.6911228253778624, 0.2169001042778865, 0.4088038789509837]
          orientation: [0, 0, 0.4861606005352047, 0.8738694813799422]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.6292209327731551, -0.2486746321036114, 0.4088038789509837]
          orientation: [0, 0, 0.5332549257917668, 0.8459545993248204]
      id: Object4
    - primitive_poses:
        - orientation: [0, 0, 0.5862970001228472, 0.8100961841947845]
          position: [1.13787402234329, 0.312492292399573, 0.4088038789509837]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.62658877759551, 0.8340127250200434, -0.1411961210490164]
          orientation: [0, 0, -0.03136565489668949, 0.9995079768030377]
      id: table_leg_left_back
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.03136565489668949, 0.9995079768030377]
          position: [0.7283596253482869, 0.8904431251004498, -0.1411961210490164]
    - primitive_poses:
        - position: [1.519998021888076, -0.8626423403358227, -0.1411961210490164]
          orientation: [0, 0, -0.03136565489668949, 0.9995079768030377]
      id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_front
      primitive_poses:
        - position: [0.6217688696408528, -0.8062119402554163, -0.1411961210490164]
          orientation: [0, 0, -0.03136565489668949, 0.9995079768030377]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, -0.03136565489668949, 0.9995079768030377]
          position: [1.124178823618182, 0.01390039238231355, 0.2088038789509836]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
robot_model_name: panda