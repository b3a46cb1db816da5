robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
name: ""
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
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.7846239323679001, 0.4473167979368729, 0.3813739926386517]
          orientation: [0, 0, 0.2291727979085785, 0.9733857553399647]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitive_poses:
        - position: [0.582610249891667, 0.7104174017263966, 0.4313739926386516]
          orientation: [0, 0, 0.472936397268589, 0.8810965691333768]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [1.272052231704081, 0.5458687302487195, 0.4313739926386516]
          orientation: [0, 0, -0.153537109129721, 0.9881428824416477]
    - primitive_poses:
        - position: [1.17417566100654, 0.3364244408099707, 0.4813739926386517]
          orientation: [0, 0, 0.005891357308172968, 0.9999826458039497]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.5371367928686068, 0.5187575047411459, 0.4813739926386517]
          orientation: [0, 0, -0.02803769033947992, 0.9996068666833114]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.7231589838582306, 0.1731324884197136, 0.4813739926386517]
          orientation: [0, 0, 0.2212713034306301, 0.9752122898518609]
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, -0.1497430141587109, 0.9887249514959477]
          position: [0.907917047890165, 0.7898220425028635, 0.4813739926386517]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
      primitive_poses:
        - position: [1.006919126543528, 1.468874670856872, -0.06862600736134836]
          orientation: [0, 0, 0.2291727979085785, 0.9733857553399647]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.2291727979085785, 0.9733857553399647]
          position: [0.2014554348857708, 1.067342304264766, -0.06862600736134836]
    - primitive_poses:
        - position: [1.765369152328618, -0.05255674671889073, -0.06862600736134836]
          orientation: [0, 0, 0.2291727979085785, 0.9733857553399647]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
      primitive_poses:
        - position: [0.959905460670861, -0.4540891133109974, -0.06862600736134836]
          orientation: [0, 0, 0.2291727979085785, 0.9733857553399647]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
      primitive_poses:
        - position: [0.9834122936071944, 0.5073927787729375, 0.2813739926386516]
          orientation: [0, 0, 0.2291727979085785, 0.9733857553399647]