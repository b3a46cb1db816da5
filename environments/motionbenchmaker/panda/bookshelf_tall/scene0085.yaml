robot_model_name: panda
name: ""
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
robot_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.4186599099180839, 0.9081430943564905]
          position: [0.7516795690593135, -0.8844337820243283, 0.6799999999999999]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.4186599099180839, 0.9081430943564905]
          position: [0.5140302119810823, -0.824388037088964, 0.6799999999999999]
      id: Can2
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.3888153469683816, -0.6683142379202915, 0.6799999999999999]
          orientation: [0, 0, -0.4186599099180839, 0.9081430943564905]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.098335117656572, -0.588362201058116, 0.08000000000000007]
          orientation: [0, 0, -0.4186599099180839, 0.9081430943564905]
    - primitive_poses:
        - orientation: [0, 0, -0.4186599099180839, 0.9081430943564905]
          position: [0.3847814506415982, -0.9347768229097958, 0.08000000000000007]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.4186599099180839, 0.9081430943564905]
          position: [0.5750536883774243, -0.5092517899063367, 0.08000000000000007]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.4186599099180839, 0.9081430943564905]
          position: [0.6130011189300901, -1.002876276719271, 0.3800000000000001]
    - primitive_poses:
        - orientation: [0, 0, -0.4186599099180839, 0.9081430943564905]
          position: [0.9455886523850685, -0.4558025918342981, 0.3800000000000001]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.6412802683231976, -0.4526889905919356, 0.3800000000000001]
          orientation: [0, 0, -0.4186599099180839, 0.9081430943564905]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.418659909918084, 0.9081430943564905]
          position: [0.8502975624328584, -0.9317147807423065, 0]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.8502975624328584, -0.9317147807423065, 0.3]
          orientation: [0, 0, -0.418659909918084, 0.9081430943564905]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.418659909918084, 0.9081430943564905]
          position: [0.8502975624328584, -0.9317147807423065, 0.6000000000000001]
    - primitive_poses:
        - position: [0.8502975624328584, -0.9317147807423065, 0.9000000000000001]
          orientation: [0, 0, -0.418659909918084, 0.9081430943564905]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [0.47009445635684, -1.256438660569688, 0.12]
          orientation: [0, 0, -0.418659909918084, 0.9081430943564905]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - id: side_right
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.418659909918084, 0.9081430943564905]
          position: [1.230500668508877, -0.6069909009149248, 0.12]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]