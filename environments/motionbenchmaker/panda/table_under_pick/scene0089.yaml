world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.2867397539205019, 0.8902379277100635, 0.3203329883157082]
          orientation: [0, 0, 0.5760458197958886, 0.8174174046933931]
      id: Can1
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [-0.1568565744986319, 0.9021874082387245, 0.3703329883157082]
          orientation: [0, 0, 0.9419877850741203, 0.3356471551661847]
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9068309023294832, 0.4214946198711142]
          position: [0.337765828019744, 1.293064800392333, 0.3703329883157082]
      id: Object1
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.5457749386216104, 0.8909217356639234, 0.4203329883157082]
          orientation: [0, 0, 0.1826527086833065, 0.9831774956795192]
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
      primitive_poses:
        - position: [-0.0610292890687848, 0.7428887106421801, 0.4203329883157082]
          orientation: [0, 0, 0.9263443112183054, 0.3766778691049996]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.7939902259695867, 0.6079305232218268]
          position: [0.4466737916973165, 0.6484265165936991, 0.4203329883157082]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9846710767309139, 0.1744215314964946]
          position: [0.08414073007419387, 1.140345909978533, 0.4203329883157082]
      id: Object5
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.5760458197958886, 0.8174174046933932]
          position: [-0.3037912538034163, 1.77262841800277, -0.1296670116842918]
      id: table_leg_left_back
    - primitive_poses:
        - orientation: [0, 0, 0.5760458197958886, 0.8174174046933932]
          position: [-0.6064994380956449, 0.9250626357991102, -0.1296670116842918]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
    - id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.5760458197958886, 0.8174174046933932]
          position: [1.297166334803497, 1.20084629211745, -0.1296670116842918]
    - primitive_poses:
        - orientation: [0, 0, 0.5760458197958886, 0.8174174046933932]
          position: [0.9944581505112685, 0.3532805099137898, -0.1296670116842918]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.5760458197958886, 0.8174174046933932]
          position: [0.3453334483539261, 1.06295446395828, 0.2203329883157081]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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