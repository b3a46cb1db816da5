robot_model_name: panda
name: ""
robot_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.5121235258352064, 0.8589118082120636]
          position: [0.4181128195216016, 0.4218582834478355, -0.3832057996091816]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [0.305173167841966, 0.4828971148295734, -0.4932057996091816]
          orientation: [0, 0, 0.5121235258352064, 0.8589118082120636]
      id: base
    - id: side_back
      primitive_poses:
        - orientation: [0, 0, 0.5121235258352064, 0.8589118082120636]
          position: [0.4715838138422477, 0.7908053753517115, -0.1332057996091816]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - id: side_cap
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.3527190666991893, 0.5708709035501842, 0.4167942003908185]
          orientation: [-0.1960977229732146, 0.3288867652594241, 0.473092156729113, 0.7934500550906208]
    - id: side_front
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.5121235258352064, 0.8589118082120636]
          position: [0.1387625218416842, 0.1749888543074353, -0.2332057996091817]
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
      primitive_poses:
        - position: [0.6130814283641041, 0.3164864688292916, -0.1332057996091816]
          orientation: [0, 0, 0.5121235258352064, 0.8589118082120636]
    - id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [-0.002735092680172205, 0.6493077608298552, -0.1332057996091816]
          orientation: [0, 0, 0.5121235258352064, 0.8589118082120636]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]