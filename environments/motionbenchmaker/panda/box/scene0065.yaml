name: ""
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.3221192564611228, -0.5237991989111224, -0.3823664201366344]
          orientation: [0, 0, -0.620504893632844, 0.7842025739422775]
    - primitive_poses:
        - position: [0.1783687578424087, -0.5577644090757775, -0.4923664201366345]
          orientation: [0, 0, -0.6205048936328438, 0.7842025739422775]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - position: [0.2588503317267939, -0.8983854833872361, -0.1323664201366344]
          orientation: [0, 0, -0.6205048936328438, 0.7842025739422775]
    - primitive_poses:
        - position: [0.2013634932379474, -0.6550847160219087, 0.4176335798633656]
          orientation: [0.2375981391143747, 0.3002797788854145, -0.5732132651218855, 0.7244347668149423]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: side_cap
    - primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      primitive_poses:
        - position: [0.0978871839580235, -0.2171433347643189, -0.2323664201366345]
          orientation: [0, 0, -0.6205048936328438, 0.7842025739422775]
      id: side_front
    - primitive_poses:
        - position: [-0.1622523164690499, -0.6382459829601628, -0.1323664201366344]
          orientation: [0, 0, -0.6205048936328438, 0.7842025739422775]
      id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.6205048936328438, 0.7842025739422775]
          position: [0.5189898321538674, -0.4772828351913923, -0.1323664201366344]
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
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda