robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.6850335518018376, 0.7285115187186536]
          position: [-0.1507551374377652, -0.5693171242506827, -0.4001214407250975]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.6850335518018376, 0.7285115187186536]
          position: [0.001449369889010586, -0.5599452135848886, -0.5101214407250976]
    - primitive_poses:
        - position: [0.02295969292304197, -0.9092835968223616, -0.1501214407250975]
          orientation: [0, 0, -0.6850335518018376, 0.7285115187186536]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
    - primitive_poses:
        - position: [0.007595176470162411, -0.6597561802241666, 0.3998785592749026]
          orientation: [0.2623068710805926, 0.2789550621551731, -0.6328238874111424, 0.6729881917268405]
      id: side_cap
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      id: side_front
      primitive_poses:
        - position: [-0.0200609531450208, -0.2106068303474155, -0.2501214407250976]
          orientation: [0, 0, -0.6850335518018376, 0.7285115187186536]
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.6850335518018376, 0.7285115187186536]
          position: [-0.3478890133484625, -0.58145553661892, -0.1501214407250975]
      id: side_left
    - id: side_right
      primitive_poses:
        - position: [0.3507877531264836, -0.5384348905508571, -0.1501214407250975]
          orientation: [0, 0, -0.6850335518018376, 0.7285115187186536]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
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
name: ""