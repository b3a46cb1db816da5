fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.0145524287324879, -0.5749010287978934, -0.4112808674581399]
          orientation: [0, 0, -0.6932661269868493, 0.7206816753412383]
    - primitive_poses:
        - position: [-0.004801391062970641, -0.5756518275651979, -0.52128086745814]
          orientation: [0, 0, -0.6932661269868493, 0.7206816753412382]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
    - id: side_back
      primitive_poses:
        - orientation: [0, 0, -0.6932661269868493, 0.7206816753412382]
          position: [0.008766062957887073, -0.9253887632631477, -0.1612808674581399]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [-0.0009249756284398641, -0.6755766663360407, 0.3887191325418601]
          orientation: [0.2654592145417796, 0.2759569291265371, -0.6404290188945281, 0.6657550979449615]
      id: side_cap
    - id: side_front
      primitive_poses:
        - position: [-0.01836884508382836, -0.2259148918672481, -0.26128086745814]
          orientation: [0, 0, -0.6932661269868493, 0.7206816753412382]
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [-0.3545383267609206, -0.5892192815860556, -0.1612808674581399]
          orientation: [0, 0, -0.6932661269868493, 0.7206816753412382]
      id: side_left
    - id: side_right
      primitive_poses:
        - orientation: [0, 0, -0.6932661269868493, 0.7206816753412382]
          position: [0.3449355446349792, -0.5620843735443403, -0.1612808674581399]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
robot_model_name: panda
name: ""