robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda
name: ""
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.2201340013182082, 0.9754696414874402]
          position: [0.8545074374542002, -0.2888762081116827, 0.3494623709742609]
      id: Can1
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - orientation: [0, 0, 0.3191214571478315, 0.9477138257870066]
          position: [0.8896698340381927, 0.09379721137526287, 0.3994623709742608]
      id: Cube
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.3451959295210569, 0.9385306442743857]
          position: [1.306825606079046, -0.4319426748643785, 0.3994623709742608]
    - primitive_poses:
        - orientation: [0, 0, -0.4420358498363867, 0.8969973843102461]
          position: [1.071836338130332, -0.5006385762750339, 0.4494623709742608]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [0.7003238528278917, -0.01248762519649171, 0.4494623709742608]
          orientation: [0, 0, -0.6531143800908447, 0.7572592729828747]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4346999745896633, 0.9005753339347831]
          position: [0.5369896638867007, -0.3477708661560622, 0.4494623709742608]
      id: Object4
    - primitive_poses:
        - position: [1.096480261007255, -0.1111324894767508, 0.4494623709742608]
          orientation: [0, 0, -0.6090905643720738, 0.7931006773373156]
      id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - position: [1.814362080342991, 0.212854006090848, -0.1005376290257392]
          orientation: [0, 0, -0.2201340013182082, 0.9754696414874402]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
      primitive_poses:
        - position: [1.001588241708448, 0.5993752697119707, -0.1005376290257392]
          orientation: [0, 0, -0.2201340013182082, 0.9754696414874402]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.2201340013182082, 0.9754696414874402]
          position: [1.084266360169759, -1.322385466885512, -0.1005376290257392]
      id: table_leg_right_back
    - primitive_poses:
        - position: [0.271492521535216, -0.9358642032643887, -0.1005376290257392]
          orientation: [0, 0, -0.2201340013182082, 0.9754696414874402]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
    - id: table_top
      primitive_poses:
        - position: [1.042927300939104, -0.3615050985867704, 0.2494623709742608]
          orientation: [0, 0, -0.2201340013182082, 0.9754696414874402]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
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