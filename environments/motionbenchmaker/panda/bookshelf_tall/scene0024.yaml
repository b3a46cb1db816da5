fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: panda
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
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.4233584704861125, 0.905962253886805]
          position: [0.4758121444182783, -1.057965576549743, 0.6799999999999999]
      id: Can1
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.4233584704861125, 0.905962253886805]
          position: [0.504247775729042, -0.7734599281194486, 0.6799999999999999]
    - primitive_poses:
        - orientation: [0, 0, -0.4233584704861125, 0.905962253886805]
          position: [0.5594654676579568, -0.4665559241674969, 0.6799999999999999]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7204128915823222, -0.8534012387283909, 0.08000000000000007]
          orientation: [0, 0, -0.4233584704861125, 0.905962253886805]
    - primitive_poses:
        - orientation: [0, 0, -0.4233584704861125, 0.905962253886805]
          position: [0.8696624640121891, -0.4678565536182849, 0.08000000000000007]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.4233584704861125, 0.905962253886805]
          position: [0.4746333669618689, -0.5375026514612247, 0.08000000000000007]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7781236398102144, -0.8051366232957323, 0.3800000000000001]
          orientation: [0, 0, -0.4233584704861125, 0.905962253886805]
    - primitive_poses:
        - position: [0.8158695097813233, -0.5128446421228197, 0.3800000000000001]
          orientation: [0, 0, -0.4233584704861125, 0.905962253886805]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.1453525081614528, -0.8128866051847111, 0.3800000000000001]
          orientation: [0, 0, -0.4233584704861125, 0.905962253886805]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, -0.4233584704861124, 0.905962253886805]
          position: [0.7871749634275458, -0.9279290160846292, 0]
    - primitive_poses:
        - orientation: [0, 0, -0.4233584704861124, 0.905962253886805]
          position: [0.7871749634275458, -0.9279290160846292, 0.3]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [0.7871749634275458, -0.9279290160846292, 0.6000000000000001]
          orientation: [0, 0, -0.4233584704861124, 0.905962253886805]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_middle_top
    - id: shelf_top
      primitive_poses:
        - position: [0.7871749634275458, -0.9279290160846292, 0.9000000000000001]
          orientation: [0, 0, -0.4233584704861124, 0.905962253886805]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.4233584704861124, 0.905962253886805]
          position: [0.403628169303877, -1.248696621552289, 0.12]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.4233584704861124, 0.905962253886805]
          position: [1.170721757551215, -0.6071614106169696, 0.12]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []