robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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
world:
  collision_objects:
    - primitive_poses:
        - position: [0.3388350902290231, 0.5046706436516638, -0.4081111895721637]
          orientation: [0, 0, 0.5515502367979026, 0.8341416763884762]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.1569118048485474, 0.582091698314936, -0.5181111895721638]
          orientation: [0, 0, 0.5515502367979026, 0.8341416763884762]
      id: base
    - primitive_poses:
        - orientation: [0, 0, 0.5515502367979026, 0.8341416763884762]
          position: [0.2939664402502715, 0.9041414257094804, -0.1581111895721637]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
    - primitive_poses:
        - position: [0.1960702721061828, 0.6741059061419488, 0.3918888104278363]
          orientation: [-0.2111946436458176, 0.3194020097203574, 0.5095139705711107, 0.7705677727979378]
      id: side_cap
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      primitive_poses:
        - position: [0.01985716944682316, 0.2600419709203916, -0.2581111895721638]
          orientation: [0, 0, 0.5515502367979026, 0.8341416763884762]
      id: side_front
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.4789615322430919, 0.4450370629132118, -0.1581111895721637]
          orientation: [0, 0, 0.5515502367979026, 0.8341416763884762]
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [-0.1651379225459972, 0.7191463337166601, -0.1581111895721637]
          orientation: [0, 0, 0.5515502367979026, 0.8341416763884762]
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world