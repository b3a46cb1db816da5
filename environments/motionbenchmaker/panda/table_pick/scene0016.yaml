robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
      primitive_poses:
        - position: [0.1623726543225416, -0.9275231340090609, 0.3725708251843052]
          orientation: [0, 0, -0.6719350270132086, 0.7406100994941661]
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [0.5672709384184963, -0.8652213178002476, 0.4225708251843052]
          orientation: [-0, -0, -0.9725625003171652, 0.2326417481382569]
    - primitive_poses:
        - orientation: [0, 0, -0.62417799378586, 0.7812821718645954]
          position: [0.1161298512646168, -1.508480975653809, 0.4225708251843052]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
    - id: Object2
      primitive_poses:
        - position: [-0.1217177384226371, -1.175853786661866, 0.4725708251843052]
          orientation: [-0, -0, -0.8898956622183106, 0.4561641265652467]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [0.3333823979387455, -0.6142182446393701, 0.4725708251843052]
          orientation: [-0, -0, -0.9681523279987413, 0.2503618776703388]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
      primitive_poses:
        - position: [-0.0982394438424329, -0.6711755251188272, 0.4725708251843052]
          orientation: [0, 0, -0.6784245694810456, 0.7346700643992908]
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.6226753493075158, 0.7824802932756603]
          position: [0.4339599236393987, -1.183962795513165, 0.4725708251843052]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, -0.6719350270132086, 0.7406100994941661]
          position: [1.0386288593844, -1.485025147117342, -0.07742917481569483]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
      primitive_poses:
        - position: [0.9513228843334343, -0.5892697861395803, -0.07742917481569483]
          orientation: [0, 0, -0.6719350270132086, 0.7406100994941661]
    - id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [-0.65335348912915, -1.649936433324721, -0.07742917481569483]
          orientation: [0, 0, -0.6719350270132086, 0.7406100994941661]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.6719350270132086, 0.7406100994941661]
          position: [-0.7406594641801155, -0.7541810723469594, -0.07742917481569483]
      id: table_leg_right_front
    - primitive_poses:
        - position: [0.1489846976021422, -1.119603109732151, 0.2725708251843051]
          orientation: [0, 0, -0.6719350270132086, 0.7406100994941661]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box