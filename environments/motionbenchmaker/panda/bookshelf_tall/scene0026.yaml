fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
name: ""
robot_model_name: panda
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
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.4594929401739423, 0.8881814217435006]
          position: [0.8229478998664572, -0.9920761673117973, 0.6799999999999999]
    - primitive_poses:
        - orientation: [0, 0, -0.4594929401739423, 0.8881814217435006]
          position: [0.5187202492229961, -0.9623812045783446, 0.6799999999999999]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.5667965244704908, -0.6833222507000992, 0.6799999999999999]
          orientation: [0, 0, -0.4594929401739423, 0.8881814217435006]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - primitive_poses:
        - position: [0.8253706814549561, -0.9903612999992848, 0.08000000000000007]
          orientation: [0, 0, -0.4594929401739423, 0.8881814217435006]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can5
      primitive_poses:
        - position: [0.6636277156936524, -0.859814353827475, 0.08000000000000007]
          orientation: [0, 0, -0.4594929401739423, 0.8881814217435006]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can6
      primitive_poses:
        - position: [0.6047317528860361, -0.6564713436636057, 0.08000000000000007]
          orientation: [0, 0, -0.4594929401739423, 0.8881814217435006]
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8920150054679835, -0.9431898284324903, 0.3800000000000001]
          orientation: [0, 0, -0.4594929401739423, 0.8881814217435006]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
      primitive_poses:
        - orientation: [0, 0, -0.4594929401739423, 0.8881814217435006]
          position: [0.5923832816092121, -0.9102418260312534, 0.3800000000000001]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.4594929401739423, 0.8881814217435006]
          position: [0.5672120931640517, -0.6830281073187584, 0.3800000000000001]
      id: Can9
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_bottom
      primitive_poses:
        - position: [0.7667904857155853, -1.154339966518921, 0]
          orientation: [0, 0, -0.4594929401739423, 0.8881814217435006]
    - id: shelf_middle_bottom
      primitive_poses:
        - position: [0.7667904857155853, -1.154339966518921, 0.3]
          orientation: [0, 0, -0.4594929401739423, 0.8881814217435006]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.7667904857155853, -1.154339966518921, 0.6000000000000001]
          orientation: [0, 0, -0.4594929401739423, 0.8881814217435006]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.7667904857155853, -1.154339966518921, 0.9000000000000001]
          orientation: [0, 0, -0.4594929401739423, 0.8881814217435006]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.358677392830792, -1.443206204449227, 0.12]
          orientation: [0, 0, -0.4594929401739423, 0.8881814217435006]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.174903578600379, -0.8654737285886154, 0.12]
          orientation: [0, 0, -0.4594929401739423, 0.8881814217435006]