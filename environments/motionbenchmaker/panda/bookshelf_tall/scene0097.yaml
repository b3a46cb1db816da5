name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.6500085470743274, 0.75992689696465]
          position: [0.2296110107252387, -1.143705960601114, 0.6799999999999999]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.6500085470743274, 0.75992689696465]
          position: [0.09453285460732934, -0.9624501321904135, 0.6799999999999999]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.6500085470743274, 0.75992689696465]
          position: [0.1632862589938981, -0.7492186098265494, 0.6799999999999999]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
      primitive_poses:
        - position: [0.5761574652966426, -1.089342135173375, 0.08000000000000007]
          orientation: [0, 0, -0.6500085470743274, 0.75992689696465]
    - primitive_poses:
        - position: [-0.03719889117863825, -0.9831153028673338, 0.08000000000000007]
          orientation: [0, 0, -0.6500085470743274, 0.75992689696465]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
    - id: Can6
      primitive_poses:
        - orientation: [0, 0, -0.6500085470743274, 0.75992689696465]
          position: [0.1469574891135592, -0.7517801549917491, 0.08000000000000007]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
      primitive_poses:
        - orientation: [0, 0, -0.6500085470743274, 0.75992689696465]
          position: [0.03894195587656568, -1.173616811153848, 0.3800000000000001]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.2739558016559469, -0.9343034937169509, 0.3800000000000001]
          orientation: [0, 0, -0.6500085470743274, 0.75992689696465]
      id: Can8
    - id: Can9
      primitive_poses:
        - orientation: [0, 0, -0.6500085470743274, 0.75992689696465]
          position: [0.2844457546393509, -0.7302119410717688, 0.3800000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.6500085470743274, 0.75992689696465]
          position: [0.1812347000632556, -1.252517884118021, 0]
    - primitive_poses:
        - orientation: [0, 0, -0.6500085470743274, 0.75992689696465]
          position: [0.1812347000632556, -1.252517884118021, 0.3]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.1812347000632556, -1.252517884118021, 0.6000000000000001]
          orientation: [0, 0, -0.6500085470743274, 0.75992689696465]
      id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.6500085470743274, 0.75992689696465]
          position: [0.1812347000632556, -1.252517884118021, 0.9000000000000001]
    - primitive_poses:
        - orientation: [0, 0, -0.6500085470743274, 0.75992689696465]
          position: [-0.3127242781154387, -1.330006772848343, 0.12]
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      id: side_left
    - primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.67519367824195, -1.1750289953877, 0.12]
          orientation: [0, 0, -0.6500085470743274, 0.75992689696465]
      id: side_right
robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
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