fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.2972321769487923, -1.133893806214838, 0.110608401434655]
          orientation: [0, 0, -0.7027768598477538, 0.7114103494204529]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1101545298523619, -0.9361631682485151, 0.110608401434655]
          orientation: [0, 0, -0.7027768598477538, 0.7114103494204529]
      id: Can2
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.176244272744115, -0.7396452694647826, 0.110608401434655]
          orientation: [0, 0, -0.7027768598477538, 0.7114103494204529]
    - primitive_poses:
        - position: [-0.02550362886374971, -1.237841955247673, 0.03060840143465493]
          orientation: [0, 0, -0.7027768598477537, 0.7114103494204529]
      id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.7027768598477537, 0.7114103494204529]
          position: [-0.02550362886374971, -1.237841955247673, 0.330608401434655]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_top
    - primitive_poses:
        - position: [-0.5254663602926488, -1.243946640510204, 0.1806084014346548]
          orientation: [0, 0, -0.7027768598477537, 0.7114103494204529]
      id: side_left
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
    - primitive_poses:
        - position: [0.4744591025651493, -1.231737269985143, 0.1806084014346548]
          orientation: [0, 0, -0.7027768598477537, 0.7114103494204529]
      id: side_right
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
robot_model_name: panda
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
robot_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""