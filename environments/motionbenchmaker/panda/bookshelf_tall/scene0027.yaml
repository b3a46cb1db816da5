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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.4957531003350969, 0.8684635072978826]
          position: [0.9331194156470602, 0.861050514361382, 0.6799999999999999]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.1956463723298211, 1.064251674040318, 0.6799999999999999]
          orientation: [0, 0, 0.4957531003350969, 0.8684635072978826]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
    - primitive_poses:
        - orientation: [0, 0, 0.4957531003350969, 0.8684635072978826]
          position: [0.03219218362190157, 0.9285041117375091, 0.6799999999999999]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.4957531003350969, 0.8684635072978826]
          position: [0.7121593526640752, 0.9915238086716569, 0.08000000000000007]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.4957531003350969, 0.8684635072978826]
          position: [0.7147297247631293, 0.7577414653660455, 0.08000000000000007]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6457453158171957, 0.5662110470488374, 0.08000000000000007]
          orientation: [0, 0, 0.4957531003350969, 0.8684635072978826]
    - primitive_poses:
        - position: [0.825183644097377, 0.9247848177367972, 0.3800000000000001]
          orientation: [0, 0, 0.4957531003350969, 0.8684635072978826]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.4957531003350969, 0.8684635072978826]
          position: [0.4988550366019633, 0.8852119292243017, 0.3800000000000001]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can9
      primitive_poses:
        - position: [0.5071355935670466, 0.6480578153800076, 0.3800000000000001]
          orientation: [0, 0, 0.4957531003350969, 0.8684635072978826]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.4957531003350969, 0.8684635072978826]
          position: [0.6385462440327357, 1.151123432713862, 0]
      id: shelf_bottom
    - primitive_poses:
        - orientation: [0, 0, 0.4957531003350969, 0.8684635072978826]
          position: [0.6385462440327357, 1.151123432713862, 0.3]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.4957531003350969, 0.8684635072978826]
          position: [0.6385462440327357, 1.151123432713862, 0.6000000000000001]
      id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4957531003350969, 0.8684635072978826]
          position: [0.6385462440327357, 1.151123432713862, 0.9000000000000001]
    - id: side_left
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [1.069089720303553, 0.8968945692057229, 0.12]
          orientation: [0, 0, 0.4957531003350969, 0.8684635072978826]
    - id: side_right
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4957531003350969, 0.8684635072978826]
          position: [0.2080027677619184, 1.405352296222002, 0.12]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
name: ""