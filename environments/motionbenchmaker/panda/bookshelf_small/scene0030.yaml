name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [0.8847941609024704, -0.5574916539567277, 0.6381892191779472]
          orientation: [0, 0, -0.2954829502609868, 0.9553480130847938]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6635511653600592, -0.5266889477939241, 0.6381892191779472]
          orientation: [0, 0, -0.2954829502609868, 0.9553480130847938]
    - primitive_poses:
        - position: [0.3267559143375791, -0.6648167768963928, 0.6381892191779472]
          orientation: [0, 0, -0.2954829502609868, 0.9553480130847938]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.2954829502609868, 0.9553480130847938]
          position: [0.9381893574191746, -0.6565544610011977, 0.5581892191779472]
      id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.9381893574191746, -0.6565544610011977, 0.8581892191779472]
          orientation: [0, 0, -0.2954829502609868, 0.9553480130847938]
    - primitive_poses:
        - position: [0.655900307986908, -1.069244287106261, 0.7081892191779471]
          orientation: [0, 0, -0.2954829502609868, 0.9553480130847938]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      primitive_poses:
        - orientation: [0, 0, -0.2954829502609868, 0.9553480130847938]
          position: [1.220478406851441, -0.2438646348961345, 0.7081892191779471]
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
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]