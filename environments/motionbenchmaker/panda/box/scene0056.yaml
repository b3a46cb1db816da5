fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.6349900688413697, 0.7725202990684665]
          position: [0.2401261485537305, -0.540456470019134, -0.3805912842663353]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.6349900688413695, 0.7725202990684664]
          position: [0.1389304604701982, -0.5604231083668467, -0.4905912842663354]
      id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.6349900688413695, 0.7725202990684664]
          position: [0.2066817892011812, -0.9038030108876353, -0.1305912842663353]
    - id: side_cap
      primitive_poses:
        - orientation: [0.2431446718002681, 0.2958065075234604, -0.5865944562492105, 0.7136428536597322]
          position: [0.1582879829647648, -0.6585316519442149, 0.4194087157336648]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      primitive_poses:
        - position: [0.07117913173921517, -0.2170432058460582, -0.2305912842663354]
          orientation: [0, 0, -0.6349900688413695, 0.7725202990684664]
      id: side_front
    - id: side_left
      primitive_poses:
        - position: [-0.2044494420505904, -0.6281744370978297, -0.1305912842663353]
          orientation: [0, 0, -0.6349900688413695, 0.7725202990684664]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - id: side_right
      primitive_poses:
        - position: [0.4823103629909868, -0.4926717796358637, -0.1305912842663353]
          orientation: [0, 0, -0.6349900688413695, 0.7725202990684664]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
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