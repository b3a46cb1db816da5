world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.5250280524429372, 0.8510849218191898]
          position: [0.2297343926746072, 0.8697676751106493, 0.3383280896260715]
      id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - id: Cube
      primitive_poses:
        - orientation: [0, 0, -0.09404131124100966, 0.9955682958893737]
          position: [-0.1979744377835774, 0.9768250669398538, 0.3883280896260715]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, 0.9415005673564729, 0.337011396939984]
          position: [0.5080421442113845, 1.332539118197608, 0.3883280896260715]
      id: Object1
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - position: [0.5902615499795036, 0.9149963763976974, 0.4383280896260715]
          orientation: [0, 0, 0.05709069339021564, 0.9983689962775408]
      id: Object2
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [-0.06622097373323954, 0.7293298662422056, 0.4383280896260715]
          orientation: [0, 0, 0.01677168999665802, 0.9998593453154579]
      id: Object3
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.2997901560081422, 0.5187588587625659, 0.4383280896260715]
          orientation: [0, 0, 0.6543150078944219, 0.7562221039113592]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.7385187736110449, 0.6742329130382456]
          position: [0.2559824534967191, 1.094002606301919, 0.4383280896260715]
      id: Object5
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
      primitive_poses:
        - position: [-0.2273449650304037, 1.79815302967498, -0.1116719103739286]
          orientation: [0, 0, 0.5250280524429372, 0.8510849218191898]
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.5250280524429372, 0.8510849218191898]
          position: [-0.6311669444967615, 0.993834803535678, -0.1116719103739286]
    - id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.5250280524429372, 0.8510849218191898]
          position: [1.291922795454943, 1.03537817957186, -0.1116719103739286]
    - primitive_poses:
        - orientation: [0, 0, 0.5250280524429372, 0.8510849218191898]
          position: [0.8881008159885858, 0.231059953432558, -0.1116719103739286]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.3303779254790911, 1.014606491553769, 0.2383280896260714]
          orientation: [0, 0, 0.5250280524429372, 0.8510849218191898]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]