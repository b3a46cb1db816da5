world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.2617741474152168, 0.9651291601361117]
          position: [1.071996138569343, -0.2919122672116951, 0.2161198661222573]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7806967233574243, -0.3935890163196613, 0.2161198661222573]
          orientation: [0, 0, -0.2617741474152168, 0.9651291601361117]
    - id: Can3
      primitive_poses:
        - position: [0.6931704416464757, -0.147257418047318, 0.2161198661222573]
          orientation: [0, 0, -0.2617741474152168, 0.9651291601361117]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.2617741474152168, 0.9651291601361117]
          position: [1.024093356021028, -0.5716271951106673, 0.1361198661222572]
      id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.024093356021028, -0.5716271951106673, 0.4361198661222573]
          orientation: [0, 0, -0.2617741474152168, 0.9651291601361117]
      id: shelf_top
    - primitive_poses:
        - orientation: [0, 0, -0.2617741474152168, 0.9651291601361117]
          position: [0.7714474929808333, -1.003101490855704, 0.2861198661222571]
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      id: side_left
    - primitive_poses:
        - orientation: [0, 0, -0.2617741474152168, 0.9651291601361117]
          position: [1.276739219061223, -0.1401528993656309, 0.2861198661222571]
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      id: side_right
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
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]