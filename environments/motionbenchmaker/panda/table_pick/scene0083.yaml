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
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
name: ""
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [-0.08626958507084263, 0.8964255502854465, 0.2514453730886024]
          orientation: [0, 0, 0.6733415539995824, 0.739331557325553]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.955001506007672, 0.296600949969953]
          position: [-0.3738688468918353, 0.8561098020728721, 0.3014453730886023]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, 0.985559353290535, 0.1693303314280773]
          position: [-0.02112527226390726, 1.289587326272699, 0.3014453730886023]
    - id: Object2
      primitive_poses:
        - position: [0.1836611561210292, 1.007678260379304, 0.3514453730886024]
          orientation: [0, 0, 0.8841803837186691, 0.4671456400814493]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.8213096421316191, 0.5704826655925944]
          position: [-0.3307977250201218, 0.6979478364203834, 0.3514453730886024]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.4536014618827572, 0.8912046419189174]
          position: [0.1123905964540571, 0.614495076150319, 0.3514453730886024]
      id: Object4
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
      primitive_poses:
        - position: [-0.2336992687097332, 1.0565469793511, 0.3514453730886024]
          orientation: [0, 0, 0.9762746001018026, 0.2165361521687906]
    - primitive_poses:
        - orientation: [0, 0, 0.6733415539995824, 0.739331557325553]
          position: [-0.8538965961263443, 1.611024814348801, -0.1985546269113977]
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.6733415539995824, 0.739331557325553]
          position: [-0.9377966691097137, 0.7149440268338663, -0.1985546269113977]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_back
      primitive_poses:
        - position: [0.838700446957421, 1.452546898713548, -0.1985546269113977]
          orientation: [0, 0, 0.6733415539995824, 0.739331557325553]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [0.7548003739740515, 0.5564661111986129, -0.1985546269113977]
          orientation: [0, 0, 0.6733415539995824, 0.739331557325553]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [-0.04954811107614628, 1.083745462773707, 0.1514453730886023]
          orientation: [0, 0, 0.6733415539995824, 0.739331557325553]