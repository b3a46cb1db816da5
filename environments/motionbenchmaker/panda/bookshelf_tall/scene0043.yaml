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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.9601380723165761, -0.7521980322964446, 0.6799999999999999]
          orientation: [0, 0, -0.1678862377990148, 0.9858063760991266]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.1678862377990148, 0.9858063760991266]
          position: [0.922078249949991, -0.2564808883243857, 0.6799999999999999]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.1678862377990148, 0.9858063760991266]
          position: [0.6645903276884768, -0.3863058395488743, 0.6799999999999999]
      id: Can3
    - primitive_poses:
        - position: [1.181126034137231, -0.1222091078300669, 0.08000000000000007]
          orientation: [0, 0, -0.1678862377990148, 0.9858063760991266]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      primitive_poses:
        - position: [0.8769242891705724, -0.3852050729019553, 0.08000000000000007]
          orientation: [0, 0, -0.1678862377990148, 0.9858063760991266]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7961413310447711, -0.0112823566671989, 0.08000000000000007]
          orientation: [0, 0, -0.1678862377990148, 0.9858063760991266]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.095881223987495, -0.3652236404775804, 0.3800000000000001]
          orientation: [0, 0, -0.1678862377990148, 0.9858063760991266]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9433763333143679, -0.1957646550898885, 0.3800000000000001]
          orientation: [0, 0, -0.1678862377990148, 0.9858063760991266]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6596732907807669, -0.4003232492191966, 0.3800000000000001]
          orientation: [0, 0, -0.1678862377990148, 0.9858063760991266]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.173969248104678, -0.4447202947296917, 0]
          orientation: [0, 0, -0.1678862377990148, 0.9858063760991266]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.173969248104678, -0.4447202947296917, 0.3]
          orientation: [0, 0, -0.1678862377990148, 0.9858063760991266]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.173969248104678, -0.4447202947296917, 0.6000000000000001]
          orientation: [0, 0, -0.1678862377990148, 0.9858063760991266]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.173969248104678, -0.4447202947296917, 0.9000000000000001]
          orientation: [0, 0, -0.1678862377990148, 0.9858063760991266]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.008465924423115, -0.9165345058873844, 0.12]
          orientation: [0, 0, -0.1678862377990148, 0.9858063760991266]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.339472571786241, 0.02709391642800099, 0.12]
          orientation: [0, 0, -0.1678862377990148, 0.9858063760991266]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world