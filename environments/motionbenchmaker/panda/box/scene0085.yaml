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
        - orientation: [0, 0, -0.1771392135657122, 0.9841858051289507]
          position: [0.4892845738190852, -0.3421376043574941, -0.3914738029949502]
      id: Can1
    - id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [0.517121298820479, -0.267312260006571, -0.5014738029949503]
          orientation: [0, 0, -0.1771392135657122, 0.9841858051289507]
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - position: [0.8451564881326035, -0.3893487896727267, -0.1414738029949502]
          orientation: [0, 0, -0.1771392135657122, 0.9841858051289507]
    - primitive_poses:
        - position: [0.6108456386239431, -0.302179839911187, 0.4085261970050499]
          orientation: [0.06782855049053117, 0.376855554631268, -0.1636385917839446, 0.909176325011205]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: side_cap
    - primitive_poses:
        - position: [0.1890861095083543, -0.1452757303404153, -0.2414738029949503]
          orientation: [0, 0, -0.1771392135657122, 0.9841858051289507]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      id: side_front
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
      primitive_poses:
        - position: [0.3950847691543232, -0.5953474493186957, -0.1414738029949502]
          orientation: [0, 0, -0.1771392135657122, 0.9841858051289507]
    - primitive_poses:
        - position: [0.6391578284866346, 0.06072292930555362, -0.1414738029949502]
          orientation: [0, 0, -0.1771392135657122, 0.9841858051289507]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_right
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world