fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.6573764577681452, 0.7535623350275714]
          position: [0.008960122504287321, -0.5912964249877607, -0.3843274963882736]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: base
      primitive_poses:
        - position: [0.1476437108569473, -0.5722995909302862, -0.4943274963882737]
          orientation: [0, 0, -0.6573764577681452, 0.7535623350275715]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.6573764577681452, 0.7535623350275715]
          position: [0.1951430457974914, -0.9190614878858281, -0.1343274963882736]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
    - id: side_cap
      primitive_poses:
        - orientation: [0.2517166660022023, 0.2885472948665831, -0.6072746720262008, 0.6961297662055423]
          position: [0.1612149494113885, -0.6713744186318695, 0.4156725036117265]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - id: side_front
      primitive_poses:
        - position: [0.1001443759164033, -0.2255376939747441, -0.2343274963882737]
          orientation: [0, 0, -0.6573764577681452, 0.7535623350275715]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
    - primitive_poses:
        - orientation: [0, 0, -0.6573764577681452, 0.7535623350275715]
          position: [-0.1991181860985948, -0.6197989258708302, -0.1343274963882736]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_right
      primitive_poses:
        - orientation: [0, 0, -0.6573764577681452, 0.7535623350275715]
          position: [0.4944056078124894, -0.5248002559897421, -0.1343274963882736]