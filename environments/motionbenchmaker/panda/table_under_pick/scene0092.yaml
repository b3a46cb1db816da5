fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.5252058918566076, 0.7454337953063835, 0.3381790747926147]
          orientation: [0, 0, 0.4015689287897676, 0.9158288024683645]
    - primitive_poses:
        - position: [0.2123247753818992, 0.9237024780550424, 0.3881790747926146]
          orientation: [0, 0, 0.4606446108561116, 0.8875846677862466]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [0.8914631385525702, 1.042272319245236, 0.3881790747926146]
          orientation: [0, 0, 0.6627274444692726, 0.7488606908813061]
      id: Object1
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.6817182245838187, 0.7321467095081142, 0.4381790747926146]
          orientation: [0, 0, 0.849024772089764, 0.5283530414201516]
    - primitive_poses:
        - position: [0.1137753401282074, 0.6720720089494503, 0.4381790747926146]
          orientation: [0, 0, 0.681618989531279, 0.7317072864953296]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.04747742129543237, 0.9988723113927706]
          position: [0.4902152114362953, 0.4422727390639701, 0.4381790747926146]
      id: Object4
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1437127843002529, 0.9896194397992942]
          position: [0.4687093089933616, 1.068910760100475, 0.4381790747926146]
    - primitive_poses:
        - orientation: [0, 0, 0.4015689287897676, 0.9158288024683645]
          position: [0.2955253733245409, 1.790756305256434, -0.1118209252073854]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [-0.3142109384506087, 1.128773201164768, -0.1118209252073854]
          orientation: [0, 0, 0.4015689287897676, 0.9158288024683645]
    - primitive_poses:
        - position: [1.545937903275466, 0.6390321607922632, -0.1118209252073854]
          orientation: [0, 0, 0.4015689287897676, 0.9158288024683645]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4015689287897676, 0.9158288024683645]
          position: [0.9362015915003166, -0.02295094329940314, -0.1118209252073854]
      id: table_leg_right_front
    - primitive_poses:
        - position: [0.6158634824124288, 0.8839026809785155, 0.2381790747926146]
          orientation: [0, 0, 0.4015689287897676, 0.9158288024683645]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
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
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]