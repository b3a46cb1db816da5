robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.5257316769602174, -0.3738111535635663, -0.3765636791422188]
          orientation: [0, 0, -0.3623011686612868, 0.932061083398865]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [0.4946158557603375, -0.4077881427396527, -0.4865636791422189]
          orientation: [0, 0, -0.3623011686612868, 0.932061083398865]
      id: base
    - id: side_back
      primitive_poses:
        - position: [0.7527323599910034, -0.6441689165850324, -0.1265636791422188]
          orientation: [0, 0, -0.3623011686612868, 0.932061083398865]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: side_cap
      primitive_poses:
        - position: [0.5683634283976706, -0.4753255066954755, 0.4234363208577813]
          orientation: [0.1387290968309755, 0.3568964261666807, -0.3346884738167659, 0.8610242761828013]
    - primitive_poses:
        - orientation: [0, 0, -0.3623011686612868, 0.932061083398865]
          position: [0.2364993515296715, -0.1714073688942731, -0.2265636791422189]
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      id: side_front
    - primitive_poses:
        - position: [0.2582350819149578, -0.6659046469703187, -0.1265636791422188]
          orientation: [0, 0, -0.3623011686612868, 0.932061083398865]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.7309966296057171, -0.1496716385089867, -0.1265636791422188]
          orientation: [0, 0, -0.3623011686612868, 0.932061083398865]
      id: side_right
robot_model_name: panda