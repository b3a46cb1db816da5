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
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
robot_model_name: panda
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.6995135339078029, 0.7146193503396178]
          position: [0.1740591865113351, -0.8774140986301321, 0.3293885776453265]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [0.596097369641779, -0.7332868938924063, 0.3793885776453265]
          orientation: [-0, -0, -0.9884872848756558, 0.1513039577775619]
      id: Cube
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
      primitive_poses:
        - position: [0.1206607247425503, -1.359162790324084, 0.3793885776453265]
          orientation: [0, 0, -0.8645121101047235, 0.502611988995765]
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - orientation: [-0, -0, -0.9855010733948424, 0.1696691908910208]
          position: [0.0392910032052336, -1.206777165175089, 0.4293885776453265]
      id: Object2
    - primitive_poses:
        - position: [0.3829378909082128, -0.6737490213749402, 0.4293885776453265]
          orientation: [0, 0, -0.7716573923737901, 0.6360384177035874]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - primitive_poses:
        - orientation: [0, 0, -0.384111401466566, 0.9232867546236061]
          position: [-0.05237097966397114, -0.8063399231804906, 0.4293885776453265]
      id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.3694284190705855, -1.113336660002398, 0.4293885776453265]
          orientation: [0, 0, -0.03421215971715917, 0.9994145927128981]
      id: Object5
    - primitive_poses:
        - position: [1.056442925209394, -1.546035476086425, -0.1206114223546735]
          orientation: [0, 0, -0.6995135339078028, 0.7146193503396178]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.6995135339078028, 0.7146193503396178]
          position: [1.037217456625722, -0.6462408432074898, -0.1206114223546735]
    - primitive_poses:
        - orientation: [0, 0, -0.6995135339078028, 0.7146193503396178]
          position: [-0.6431691591174846, -1.582350250077805, -0.1206114223546735]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.6995135339078028, 0.7146193503396178]
          position: [-0.6623946277011559, -0.6825556171988689, -0.1206114223546735]
      id: table_leg_right_front
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
      primitive_poses:
        - orientation: [0, 0, -0.6995135339078028, 0.7146193503396178]
          position: [0.1970241487541189, -1.114295546642647, 0.2293885776453264]