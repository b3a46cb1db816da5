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
robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.927251795049268, 0.8071847186452331, 0.6799999999999999]
          orientation: [0, 0, 0.4696288819759202, 0.8828639267826311]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8108224259631013, 0.6444713349359694, 0.6799999999999999]
          orientation: [0, 0, 0.4696288819759202, 0.8828639267826311]
      id: Can2
    - primitive_poses:
        - position: [0.5739516188894591, 0.562934293026377, 0.6799999999999999]
          orientation: [0, 0, 0.4696288819759202, 0.8828639267826311]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.6151447371930674, 1.017541798650035, 0.08000000000000007]
          orientation: [0, 0, 0.4696288819759202, 0.8828639267826311]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4696288819759202, 0.8828639267826311]
          position: [0.8484943842978853, 0.6190808064173261, 0.08000000000000007]
    - primitive_poses:
        - orientation: [0, 0, 0.4696288819759202, 0.8828639267826311]
          position: [0.3037122856879934, 0.7450729393779643, 0.08000000000000007]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.012084630614472, 0.7500082238213134, 0.3800000000000001]
          orientation: [0, 0, 0.4696288819759202, 0.8828639267826311]
    - primitive_poses:
        - position: [0.2775463805846208, 1.003894132077615, 0.3800000000000001]
          orientation: [0, 0, 0.4696288819759202, 0.8828639267826311]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.4696288819759202, 0.8828639267826311]
          position: [0.5923142989044259, 0.5505580277296448, 0.3800000000000001]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.7622543721654336, 1.038984170309795, 0]
          orientation: [0, 0, 0.4696288819759203, 0.8828639267826311]
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.7622543721654336, 1.038984170309795, 0.3]
          orientation: [0, 0, 0.4696288819759203, 0.8828639267826311]
    - primitive_poses:
        - position: [0.7622543721654336, 1.038984170309795, 0.6000000000000001]
          orientation: [0, 0, 0.4696288819759203, 0.8828639267826311]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.4696288819759203, 0.8828639267826311]
          position: [0.7622543721654336, 1.038984170309795, 0.9000000000000001]
    - primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      id: side_left
      primitive_poses:
        - orientation: [0, 0, 0.4696288819759203, 0.8828639267826311]
          position: [1.176872771037231, 0.7595354570957483, 0.12]
    - primitive_poses:
        - orientation: [0, 0, 0.4696288819759203, 0.8828639267826311]
          position: [0.3476359732936358, 1.318432883523842, 0.12]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
name: ""