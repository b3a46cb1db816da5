robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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
        - position: [0.7500851088404599, -0.538698279893861, 0.3214972930621023]
          orientation: [0, 0, -0.3197527745968065, 0.9475010095707781]
      id: Can1
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - orientation: [0, 0, -0.6900733366148211, 0.7237394490376269]
          position: [0.9701016804132514, -0.1242137677982487, 0.3714972930621022]
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, -0.1400130233891121, 0.9901496620619732]
          position: [1.163415549732688, -0.9106132221854599, 0.3714972930621022]
      id: Object1
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - orientation: [0, 0, -0.6303072925770176, 0.7763457457371875]
          position: [0.8090341452313414, -0.8537991597861633, 0.4214972930621023]
    - id: Object3
      primitive_poses:
        - orientation: [0, 0, -0.4071674901304069, 0.9133535104114424]
          position: [0.8088762570831732, -0.1950977940306409, 0.4214972930621023]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - id: Object4
      primitive_poses:
        - position: [0.5349957798453492, -0.697938731669418, 0.4214972930621023]
          orientation: [0, 0, -0.5107753551917588, 0.8597142179403179]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, -0.8144503686103384, 0.5802332264447488]
          position: [1.065257046668813, -0.5764003145391405, 0.4214972930621023]
      id: Object5
    - primitive_poses:
        - position: [1.816124203065017, -0.2631754598129912, -0.1285027069378978]
          orientation: [0, 0, -0.3197527745968065, 0.9475010095707781]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.3197527745968065, 0.9475010095707781]
          position: [1.100159509417258, 0.2821634783253659, -0.1285027069378978]
      id: table_leg_left_front
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.7860395421370094, -1.61555321448098, -0.1285027069378978]
          orientation: [0, 0, -0.3197527745968065, 0.9475010095707781]
    - primitive_poses:
        - orientation: [0, 0, -0.3197527745968065, 0.9475010095707781]
          position: [0.07007484848925047, -1.070214276342623, -0.1285027069378978]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
    - id: table_top
      primitive_poses:
        - position: [0.9430995257771339, -0.6666948680778072, 0.2214972930621022]
          orientation: [0, 0, -0.3197527745968065, 0.9475010095707781]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world