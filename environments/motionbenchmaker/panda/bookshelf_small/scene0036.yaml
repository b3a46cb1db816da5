world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.2147586141137161, 0.9766671580758493]
          position: [0.8307382225786396, -0.7649762123870907, 0.09948125315405243]
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.2147586141137161, 0.9766671580758493]
          position: [0.8883948496613061, -0.163448157731782, 0.09948125315405243]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.2147586141137161, 0.9766671580758493]
          position: [0.5798662202454233, -0.3543183682498688, 0.09948125315405243]
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, -0.2147586141137161, 0.9766671580758493]
          position: [1.105011585060487, -0.4098502550974414, 0.01948125315405236]
    - primitive_poses:
        - position: [1.105011585060487, -0.4098502550974414, 0.3194812531540524]
          orientation: [0, 0, -0.2147586141137161, 0.9766671580758493]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      id: side_left
      primitive_poses:
        - orientation: [0, 0, -0.2147586141137161, 0.9766671580758493]
          position: [0.895263899741736, -0.8637289927613974, 0.1694812531540523]
    - primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      id: side_right
      primitive_poses:
        - orientation: [0, 0, -0.2147586141137161, 0.9766671580758493]
          position: [1.314759270379238, 0.04402848256651451, 0.1694812531540523]
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
name: ""