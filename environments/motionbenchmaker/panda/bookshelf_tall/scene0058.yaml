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
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
name: ""
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.05640272181813222, 0.9984080994120123]
          position: [1.215206375292126, 0.0864563216850695, 0.6799999999999999]
    - primitive_poses:
        - orientation: [0, 0, 0.05640272181813222, 0.9984080994120123]
          position: [0.9688252174643776, 0.4843538019301283, 0.6799999999999999]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.8007689315765962, 0.1912330618224858, 0.6799999999999999]
          orientation: [0, 0, 0.05640272181813222, 0.9984080994120123]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.05640272181813222, 0.9984080994120123]
          position: [1.225414013562132, -0.003600180887319782, 0.08000000000000007]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.05640272181813222, 0.9984080994120123]
          position: [0.9830204238109009, 0.3591171308171214, 0.08000000000000007]
      id: Can5
    - id: Can6
      primitive_poses:
        - orientation: [0, 0, 0.05640272181813222, 0.9984080994120123]
          position: [0.7814366796515655, 0.3617911232628423, 0.08000000000000007]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can7
      primitive_poses:
        - position: [1.218645792420899, 0.0561121941492212, 0.3800000000000001]
          orientation: [0, 0, 0.05640272181813222, 0.9984080994120123]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.05640272181813222, 0.9984080994120123]
          position: [1.025976768504327, -0.01986359558176734, 0.3800000000000001]
    - primitive_poses:
        - position: [0.7757847410237895, 0.411655138043511, 0.3800000000000001]
          orientation: [0, 0, 0.05640272181813222, 0.9984080994120123]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [1.307729726412776, 0.1580680388980702, 0]
          orientation: [0, 0, 0.05640272181813222, 0.9984080994120121]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.307729726412776, 0.1580680388980702, 0.3]
          orientation: [0, 0, 0.05640272181813222, 0.9984080994120121]
    - id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.05640272181813222, 0.9984080994120121]
          position: [1.307729726412776, 0.1580680388980702, 0.6000000000000001]
    - primitive_poses:
        - position: [1.307729726412776, 0.1580680388980702, 0.9000000000000001]
          orientation: [0, 0, 0.05640272181813222, 0.9984080994120121]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.364042660704882, -0.3387506940734362, 0.12]
          orientation: [0, 0, 0.05640272181813222, 0.9984080994120121]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.25141679212067, 0.6548867718695767, 0.12]
          orientation: [0, 0, 0.05640272181813222, 0.9984080994120121]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world