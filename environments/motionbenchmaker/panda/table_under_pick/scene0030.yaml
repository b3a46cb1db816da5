robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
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
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.5783791623507326, 0.8157680703229718]
          position: [0.3678670691626384, -0.7826462296296861, 0.3139544525705328]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, -0.5537909314566732, 0.8326557537400137]
          position: [0.6366248781147636, -0.5613836699993944, 0.3639544525705327]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
    - primitive_poses:
        - orientation: [0, 0, -0.2814935776931718, 0.9595631118991071]
          position: [0.4907515482888037, -1.28155499881623, 0.3639544525705327]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - orientation: [-0, -0, -0.9855854221946327, 0.1691785316091488]
          position: [0.3381993627156277, -1.11567671252227, 0.4139544525705328]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
      primitive_poses:
        - position: [0.5077466993804607, -0.5739015865500592, 0.4139544525705328]
          orientation: [0, 0, -0.3206774347273166, 0.9471884621640552]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
      primitive_poses:
        - orientation: [0, 0, -0.442173297705728, 0.8969296375948571]
          position: [0.1381962237711193, -0.6801024198876845, 0.4139544525705328]
    - primitive_poses:
        - orientation: [0, 0, -0.1752480035958258, 0.984524320286542]
          position: [0.6108086529315226, -0.9767874184420947, 0.4139544525705328]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, -0.5783791623507325, 0.8157680703229718]
          position: [1.420883700415219, -1.1513038859381, -0.1360455474294673]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.123024120209982, -0.302022030203527, -0.1360455474294673]
          orientation: [0, 0, -0.5783791623507325, 0.8157680703229718]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, -0.5783791623507325, 0.8157680703229718]
          position: [-0.1833153604167515, -1.713927537436881, -0.1360455474294673]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
      primitive_poses:
        - position: [-0.4811749406219888, -0.8646456817023085, -0.1360455474294673]
          orientation: [0, 0, -0.5783791623507325, 0.8157680703229718]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
      primitive_poses:
        - position: [0.4698543798966154, -1.007974783820204, 0.2139544525705327]
          orientation: [0, 0, -0.5783791623507325, 0.8157680703229718]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]