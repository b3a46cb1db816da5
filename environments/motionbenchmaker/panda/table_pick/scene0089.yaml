name: ""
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
robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.1529042217511679, 0.9882410125929149]
          position: [0.8550986898991434, 0.4046560682648447, 0.2856698795576974]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
      primitive_poses:
        - position: [0.6266588054273677, 0.6682958947654585, 0.3356698795576973]
          orientation: [0, 0, 0.1158007535856564, 0.9932724628564883]
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.4769030516604245, 0.8789559029422207]
          position: [1.339157284939733, 0.4441854524660073, 0.3356698795576973]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitive_poses:
        - position: [1.156728897190878, 0.1487972937244182, 0.3856698795576974]
          orientation: [0, 0, 0.2360218526303815, 0.9717477476592999]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
    - primitive_poses:
        - position: [0.6128212197783025, 0.4600853239578426, 0.3856698795576974]
          orientation: [0, 0, -0.5520259812048598, 0.8338269101407149]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - primitive_poses:
        - position: [0.8585883164025877, 0.1278190570665808, 0.3856698795576974]
          orientation: [0, 0, -0.2695791558242186, 0.9629782337857391]
      id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.7956903989429128, 0.6057035488009531]
          position: [1.086038532262029, 0.6285874388575883, 0.3856698795576974]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - position: [1.269579753258987, 1.387096020694091, -0.1643301204423026]
          orientation: [0, 0, 0.1529042217511679, 0.9882410125929149]
    - id: table_leg_left_front
      primitive_poses:
        - position: [0.4116632151117813, 1.115104819414501, -0.1643301204423026]
          orientation: [0, 0, 0.1529042217511679, 0.9882410125929149]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_back
      primitive_poses:
        - position: [1.783340911231546, -0.2334129958061862, -0.1643301204423026]
          orientation: [0, 0, 0.1529042217511679, 0.9882410125929149]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1529042217511679, 0.9882410125929149]
          position: [0.9254243730843408, -0.5054041970857766, -0.1643301204423026]
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1529042217511679, 0.9882410125929149]
          position: [1.097502063171664, 0.4408459118041572, 0.1856698795576973]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []