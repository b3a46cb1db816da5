world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.2566976027631808, 0.9664917696160874]
          position: [0.818929894169991, -0.3641497832318403, 0.2054642230571513]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [1.021744057690158, 0.06838946613544483, 0.2554642230571512]
          orientation: [0, 0, -0.5898213090441131, 0.8075337908703814]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.1373138887367232, 0.9905275846537535]
          position: [1.280275731125831, -0.6415379825730645, 0.2554642230571512]
      id: Object1
    - id: Object2
      primitive_poses:
        - position: [1.040595699282066, -0.5691439947694281, 0.3054642230571513]
          orientation: [0, 0, 0.2231127134600523, 0.9747926533845506]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - orientation: [0, 0, 0.1586334668782699, 0.9873375426804052]
          position: [0.7656474815070325, -0.08489583401089951, 0.3054642230571513]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - orientation: [0, 0, -0.1454350632284339, 0.9893677993465027]
          position: [0.5492229209116559, -0.4464693617604678, 0.3054642230571513]
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, -0.7197021321255234, 0.6942829689787701]
          position: [1.235242236495668, -0.2407886634258405, 0.3054642230571513]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, -0.2566976027631808, 0.9664917696160874]
          position: [1.844362174027594, 0.08068869994168129, -0.2445357769428488]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, -0.2566976027631808, 0.9664917696160874]
          position: [1.062970760703449, 0.5272617165731107, -0.2445357769428488]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
    - primitive_poses:
        - position: [1.000835364834895, -1.395272858559482, -0.2445357769428488]
          orientation: [0, 0, -0.2566976027631808, 0.9664917696160874]
      id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.2566976027631808, 0.9664917696160874]
          position: [0.2194439515107494, -0.9486998419280526, -0.2445357769428488]
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.2566976027631808, 0.9664917696160874]
          position: [1.031903062769172, -0.4340055709931856, 0.1054642230571512]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
robot_model_name: panda
name: ""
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
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]