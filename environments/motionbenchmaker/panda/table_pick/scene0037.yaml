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
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
      primitive_poses:
        - position: [0.5418489467102595, -0.7082606279268562, 0.3201385756115547]
          orientation: [0, 0, -0.5182150258960107, 0.8552503650601951]
    - id: Cube
      primitive_poses:
        - orientation: [0, 0, -0.1154770773266864, 0.9933101452276054]
          position: [0.7904715705804739, -0.4831156669187417, 0.3701385756115546]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.5033693166715835, 0.8640713691782543]
          position: [0.8911054192491918, -1.175302316038052, 0.3701385756115546]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - orientation: [0, 0, -0.1365715962246663, 0.9906302030044545]
          position: [0.3949030392661907, -0.9255182783554947, 0.4201385756115547]
      id: Object2
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
      primitive_poses:
        - orientation: [0, 0, -0.2654769303086725, 0.9641172125182106]
          position: [0.6130384761430456, -0.3383535692862613, 0.4201385756115547]
    - primitive_poses:
        - orientation: [0, 0, -0.513581884511891, 0.8580405863950812]
          position: [0.2834543191383432, -0.714908820397534, 0.4201385756115547]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
      primitive_poses:
        - orientation: [0, 0, -0.8615498528969534, 0.5076729764063064]
          position: [0.7962919079701889, -0.7984889010902703, 0.4201385756115547]
    - primitive_poses:
        - position: [1.585429602347826, -0.8833151548991485, -0.1298614243884454]
          orientation: [0, 0, -0.5182150258960107, 0.8552503650601951]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.5182150258960107, 0.8552503650601951]
          position: [1.168813865863752, -0.08554869276011359, -0.1298614243884454]
      id: table_leg_left_front
    - id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.07853739608520512, -1.670255990480178, -0.1298614243884454]
          orientation: [0, 0, -0.5182150258960107, 0.8552503650601951]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.3380783403988696, -0.8724895283411433, -0.1298614243884454]
          orientation: [0, 0, -0.5182150258960107, 0.8552503650601951]
    - id: table_top
      primitive_poses:
        - orientation: [0, 0, -0.5182150258960107, 0.8552503650601951]
          position: [0.6236756309744785, -0.877902341620146, 0.2201385756115546]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box