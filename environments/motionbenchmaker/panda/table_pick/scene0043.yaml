robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.3201288118447153, 0.7472803526174131, 0.2517670972053992]
          orientation: [0, 0, 0.4564546347946095, 0.8897466866330663]
    - primitive_poses:
        - position: [0.02287342361703792, 0.953084568171563, 0.3017670972053991]
          orientation: [0, 0, 0.5289980101775018, 0.8486230642801571]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6109028745391863, 0.7917055499867102]
          position: [0.7667301645870925, 1.1358507449116, 0.3017670972053991]
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.9066165744903582, 0.4219554323140883]
          position: [0.6559844125155189, 0.8412580368220555, 0.3517670972053992]
    - id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.05934192005486263, 0.9982377154386636]
          position: [0.04717778726529731, 0.7837839287872443, 0.3517670972053992]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitive_poses:
        - position: [0.4442193361171638, 0.5213512015953234, 0.3517670972053992]
          orientation: [0, 0, 0.8418694184249895, 0.5396812784605094]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.9426554329116179, 0.3337674861369966]
          position: [0.4031124865199767, 0.9556538291942198, 0.3517670972053992]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - orientation: [0, 0, 0.4564546347946093, 0.8897466866330663]
          position: [0.07392686090303353, 1.776774949558264, -0.1982329027946009]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.4564546347946093, 0.8897466866330663]
          position: [-0.4510416385711024, 1.045742751526006, -0.1982329027946009]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.4564546347946093, 0.8897466866330663]
          position: [1.454765457186187, 0.7851677838848963, -0.1982329027946009]
      id: table_leg_right_back
    - primitive_poses:
        - position: [0.9297969577120516, 0.054135585852638, -0.1982329027946009]
          orientation: [0, 0, 0.4564546347946093, 0.8897466866330663]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.5018619093075426, 0.9154552677054508, 0.1517670972053991]
          orientation: [0, 0, 0.4564546347946093, 0.8897466866330663]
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
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""