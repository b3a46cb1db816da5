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
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.7051828512766394, 0.7090254905610581]
          position: [-0.07280751726472387, -0.5822042066846034, -0.4023820060011817]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - id: base
      primitive_poses:
        - position: [-0.03619486201079522, -0.5820052398677086, -0.5123820060011818]
          orientation: [0, 0, -0.7051828512766394, 0.7090254905610581]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.7051828512766394, 0.7090254905610581]
          position: [-0.03429285962505083, -0.9320000718108739, -0.1523820060011817]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitive_poses:
        - orientation: [0.2700222591601972, 0.2714936479479961, -0.6514375129608935, 0.6549872864332854]
          position: [-0.03565143275772539, -0.6820037632800415, 0.3976179939988184]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: side_cap
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      primitive_poses:
        - position: [-0.03809686439653961, -0.2320104079245432, -0.2523820060011818]
          orientation: [0, 0, -0.7051828512766394, 0.7090254905610581]
      id: side_front
    - primitive_poses:
        - orientation: [0, 0, -0.7051828512766394, 0.7090254905610581]
          position: [-0.3861896939539606, -0.5839072422534529, -0.1523820060011817]
      id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - primitive_poses:
        - orientation: [0, 0, -0.7051828512766394, 0.7090254905610581]
          position: [0.3137999699323702, -0.5801032374819642, -0.1523820060011817]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""