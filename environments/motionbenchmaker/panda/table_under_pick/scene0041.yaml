robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.1978362558882879, 0.9802350819349938]
          position: [0.8750569842425522, -0.2479398482118473, 0.3808177593576835]
    - id: Cube
      primitive_poses:
        - position: [1.056383984639123, 0.1398415407782773, 0.4308177593576834]
          orientation: [0, 0, -0.608953564678408, 0.7932058724350571]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, -0.5490758951002505, 0.8357724938162651]
          position: [1.351103197863436, -0.4477469288680007, 0.4308177593576834]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
      primitive_poses:
        - orientation: [0, 0, -0.6408203988182971, 0.7676908339027885]
          position: [1.040939372521756, -0.5655495223839456, 0.4808177593576834]
    - primitive_poses:
        - position: [0.7949902559249227, -0.03269715612800927, 0.4808177593576834]
          orientation: [0, 0, -0.6024332872140252, 0.7981692392321968]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitive_poses:
        - position: [0.6307136891475581, -0.4795832695495456, 0.4808177593576834]
          orientation: [0, 0, -0.8011714815491298, 0.5984348395208725]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
    - primitive_poses:
        - position: [1.135252736430626, -0.138791746910481, 0.4808177593576834]
          orientation: [0, 0, 0.252054689494166, 0.9677129912861558]
      id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.832936562293086, 0.2545515805896131, -0.06918224064231659]
          orientation: [0, 0, -0.1978362558882879, 0.9802350819349938]
    - id: table_leg_left_front
      primitive_poses:
        - position: [1.003387093752099, 0.603618449890276, -0.06918224064231659]
          orientation: [0, 0, -0.1978362558882879, 0.9802350819349938]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.1978362558882879, 0.9802350819349938]
          position: [1.173588031391835, -1.31237519332114, -0.06918224064231659]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.3440385628508472, -0.9633083240204772, -0.06918224064231659]
          orientation: [0, 0, -0.1978362558882879, 0.9802350819349938]
      id: table_leg_right_front
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1978362558882879, 0.9802350819349938]
          position: [1.088487562571967, -0.354378371715432, 0.2808177593576834]
      id: table_top
name: ""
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
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world