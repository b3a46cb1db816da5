fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.3644182465819373, 0.9312353846145165]
          position: [1.01941244734749, -0.5329314041850761, 0.466575620937021]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - position: [0.7391984248409006, -0.5414604343384579, 0.466575620937021]
          orientation: [0, 0, -0.3644182465819373, 0.9312353846145165]
    - primitive_poses:
        - position: [0.6515086135201136, -0.3416710494883174, 0.466575620937021]
          orientation: [0, 0, -0.3644182465819373, 0.9312353846145165]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.8452142205613418, -0.8687569412239189, 0.3865756209370209]
          orientation: [0, 0, -0.3644182465819373, 0.9312353846145165]
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.3644182465819373, 0.9312353846145165]
          position: [0.8452142205613418, -0.8687569412239189, 0.686575620937021]
      id: shelf_top
    - primitive_poses:
        - position: [0.5058550545450637, -1.235956282782065, 0.5365756209370208]
          orientation: [0, 0, -0.3644182465819373, 0.9312353846145165]
      id: side_left
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      primitive_poses:
        - orientation: [0, 0, -0.3644182465819373, 0.9312353846145165]
          position: [1.18457338657762, -0.5015575996657725, 0.5365756209370208]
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