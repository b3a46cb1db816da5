fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - position: [0.8588073898435641, 0.8451081945157587, 0.6799999999999999]
          orientation: [0, 0, 0.225795131229227, 0.9741748091144505]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - position: [0.6452268655931241, 0.8264741938681257, 0.6799999999999999]
          orientation: [0, 0, 0.225795131229227, 0.9741748091144505]
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.225795131229227, 0.9741748091144505]
          position: [0.5076099924291979, 0.6527741450085061, 0.6799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [1.071989937962453, 0.4099345975159329, 0.08000000000000007]
          orientation: [0, 0, 0.225795131229227, 0.9741748091144505]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
    - id: Can5
      primitive_poses:
        - position: [0.9143214330713298, 0.2771663265219846, 0.08000000000000007]
          orientation: [0, 0, 0.225795131229227, 0.9741748091144505]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6904157674680631, 0.2796092336310574, 0.08000000000000007]
          orientation: [0, 0, 0.225795131229227, 0.9741748091144505]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.185945900733217, 0.1773141196385617, 0.3800000000000001]
          orientation: [0, 0, 0.225795131229227, 0.9741748091144505]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8092636432451166, 0.4916227944408708, 0.3800000000000001]
          orientation: [0, 0, 0.225795131229227, 0.9741748091144505]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5826131748969392, 0.4996687196867358, 0.3800000000000001]
          orientation: [0, 0, 0.225795131229227, 0.9741748091144505]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.108520365542236, 0.5626743366781051, 0]
          orientation: [0, 0, 0.225795131229227, 0.9741748091144505]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.108520365542236, 0.5626743366781051, 0.3]
          orientation: [0, 0, 0.225795131229227, 0.9741748091144505]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.108520365542236, 0.5626743366781051, 0.6000000000000001]
          orientation: [0, 0, 0.225795131229227, 0.9741748091144505]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.108520365542236, 0.5626743366781051, 0.9000000000000001]
          orientation: [0, 0, 0.225795131229227, 0.9741748091144505]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.32848429440644, 0.1136577779649289, 0.12]
          orientation: [0, 0, 0.225795131229227, 0.9741748091144505]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.8885564366780311, 1.011690895391281, 0.12]
          orientation: [0, 0, 0.225795131229227, 0.9741748091144505]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []