world:
  collision_objects:
    - primitive_poses:
        - position: [0.510103666913107, -0.2052092798291838, -0.423939781067076]
          orientation: [0, 0, -0.1582504520495989, 0.9873990046714133]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.5281042130702772, -0.1504948166332813, -0.5339397810670761]
          orientation: [0, 0, -0.1582504520495989, 0.9873990046714133]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
    - primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - position: [0.8605739691685454, -0.2598742538230839, -0.1739397810670759]
          orientation: [0, 0, -0.1582504520495989, 0.9873990046714133]
      id: side_back
    - primitive_poses:
        - position: [0.6230955719554968, -0.1817460844017963, 0.3760602189329241]
          orientation: [0.06059583624048162, 0.3780859240283931, -0.1461894326010575, 0.9121446313374287]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: side_cap
    - primitive_poses:
        - position: [0.195634456972009, -0.04111537944347875, -0.2739397810670761]
          orientation: [0, 0, -0.1582504520495989, 0.9873990046714133]
      id: side_front
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
    - primitive_poses:
        - orientation: [0, 0, -0.1582504520495989, 0.9873990046714133]
          position: [0.4187247758804746, -0.4829645727315496, -0.1739397810670759]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
    - primitive_poses:
        - position: [0.6374836502600798, 0.1819749394649869, -0.1739397810670759]
          orientation: [0, 0, -0.1582504520495989, 0.9873990046714133]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_right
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
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda