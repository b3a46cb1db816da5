name: ""
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.5713469422248405, 0.8207086399023253]
          position: [0.3547179777588279, 0.8376119563357789, 0.3666753249501039]
    - primitive_poses:
        - position: [-0.1727771056608376, 0.9429022057921954, 0.4166753249501038]
          orientation: [0, 0, 0.3879948506019761, 0.9216615408632121]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.5656630590020203, 0.8246364675907056]
          position: [0.4066828147158739, 1.245973183249558, 0.4166753249501038]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      primitive_poses:
        - position: [0.5091884246741485, 0.8907800376135264, 0.4666753249501039]
          orientation: [0, 0, 0.8888024332841331, 0.4582905569485413]
    - primitive_poses:
        - position: [-0.02062534529235921, 0.7092296598385939, 0.4666753249501039]
          orientation: [0, 0, 0.8340770786473432, 0.55164791930643]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.3989173615872775, 0.5572365278940022, 0.4666753249501039]
          orientation: [0, 0, 0.3633177318279858, 0.9316652970564954]
    - primitive_poses:
        - position: [0.2432066249339266, 0.9884553874170072, 0.4666753249501039]
          orientation: [0, 0, 0.8133633557824361, 0.5817560068192972]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
    - primitive_poses:
        - orientation: [0, 0, 0.5713469422248405, 0.8207086399023253]
          position: [-0.2698124663592117, 1.730555106178955, -0.08332467504989613]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      primitive_poses:
        - position: [-0.5822252752577964, 0.8865182368206928, -0.08332467504989613]
          orientation: [0, 0, 0.5713469422248405, 0.8207086399023253]
    - id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.5713469422248405, 0.8207086399023253]
          position: [1.324479397984173, 1.140442022703851, -0.08332467504989613]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.5713469422248405, 0.8207086399023253]
          position: [1.012066589085588, 0.2964051533455886, -0.08332467504989613]
    - primitive_poses:
        - orientation: [0, 0, 0.5713469422248405, 0.8207086399023253]
          position: [0.3711270613631881, 1.013480129762272, 0.2666753249501038]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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