world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.670778020731059, 0.7416581738942294]
          position: [0.2974074120291707, -1.088393256089838, 0.6799999999999999]
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, -0.670778020731059, 0.7416581738942294]
          position: [-0.2818684447495908, -0.9456696590492122, 0.6799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.670778020731059, 0.7416581738942294]
          position: [0.2916917087443389, -0.6869486199671567, 0.6799999999999999]
      id: Can3
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
      primitive_poses:
        - orientation: [0, 0, -0.670778020731059, 0.7416581738942294]
          position: [-0.2022585244879764, -1.13866924503775, 0.08000000000000007]
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.355970236949605, -0.8814908384252079, 0.08000000000000007]
          orientation: [0, 0, -0.670778020731059, 0.7416581738942294]
    - primitive_poses:
        - position: [0.1660134585996283, -0.6995942654944689, 0.08000000000000007]
          orientation: [0, 0, -0.670778020731059, 0.7416581738942294]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-0.287198406378862, -1.147215828366903, 0.3800000000000001]
          orientation: [0, 0, -0.670778020731059, 0.7416581738942294]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.2558088796800049, -0.8915689944952313, 0.3800000000000001]
          orientation: [0, 0, -0.670778020731059, 0.7416581738942294]
    - primitive_poses:
        - orientation: [0, 0, -0.670778020731059, 0.7416581738942294]
          position: [-0.2308913198677722, -0.7395305084865214, 0.3800000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can9
    - primitive_poses:
        - orientation: [0, 0, -0.670778020731059, 0.7416581738942294]
          position: [0.03152275626390572, -1.215651294998185, 0]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.670778020731059, 0.7416581738942294]
          position: [0.03152275626390572, -1.215651294998185, 0.3]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_middle_top
      primitive_poses:
        - position: [0.03152275626390572, -1.215651294998185, 0.6000000000000001]
          orientation: [0, 0, -0.670778020731059, 0.7416581738942294]
    - primitive_poses:
        - orientation: [0, 0, -0.670778020731059, 0.7416581738942294]
          position: [0.03152275626390572, -1.215651294998185, 0.9000000000000001]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: side_left
      primitive_poses:
        - orientation: [0, 0, -0.670778020731059, 0.7416581738942294]
          position: [-0.465965245679877, -1.265708141902308, 0.12]
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
    - primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.670778020731059, 0.7416581738942294]
          position: [0.5290107582076885, -1.165594448094062, 0.12]
      id: side_right
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]