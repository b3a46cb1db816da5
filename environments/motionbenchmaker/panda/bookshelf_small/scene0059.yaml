world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.07448967261868081, 0.9972217850975588]
          position: [1.123956881497215, -0.6006350458911444, 0.4883195919384875]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9823659087554302, -0.1969050892168933, 0.4883195919384875]
          orientation: [0, 0, -0.07448967261868081, 0.9972217850975588]
    - primitive_poses:
        - orientation: [0, 0, -0.07448967261868081, 0.9972217850975588]
          position: [0.7959026310845602, -0.09186058339223817, 0.4883195919384875]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, -0.07448967261868082, 0.9972217850975589]
          position: [1.279323650208828, -0.2395645647107149, 0.4083195919384874]
    - primitive_poses:
        - orientation: [0, 0, -0.07448967261868082, 0.9972217850975589]
          position: [1.279323650208828, -0.2395645647107149, 0.7083195919384875]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      primitive_poses:
        - position: [1.205040925908694, -0.7340158533838766, 0.5583195919384873]
          orientation: [0, 0, -0.07448967261868082, 0.9972217850975589]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      primitive_poses:
        - position: [1.353606374508962, 0.2548867239624468, 0.5583195919384873]
          orientation: [0, 0, -0.07448967261868082, 0.9972217850975589]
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
robot_model_name: panda