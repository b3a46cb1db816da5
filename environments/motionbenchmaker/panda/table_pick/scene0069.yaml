world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.3521345323554838, 0.935949395599348]
          position: [0.6778350184476495, 0.6044438023750235, 0.2257133589649631]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.3008017155615229, 0.9536867032287095]
          position: [0.3206094930826019, 0.9073941846233609, 0.275713358964963]
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.3067721090277308, 0.9517829968657131]
          position: [1.159777591319624, 0.9845220006835145, 0.275713358964963]
    - primitive_poses:
        - orientation: [0, 0, 0.8504417498397122, 0.5260692256058783]
          position: [0.9557585946405084, 0.6956245460071512, 0.3257133589649631]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitive_poses:
        - orientation: [0, 0, 0.6479919036312441, 0.7616472233444802]
          position: [0.4574166193910397, 0.7444650522681358, 0.3257133589649631]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.4134389273724584, 0.9105318519047596]
          position: [0.7540240790492545, 0.3272413802071769, 0.3257133589649631]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - primitive_poses:
        - position: [0.6949783183629228, 0.9517410537832187, 0.3257133589649631]
          orientation: [0, 0, 0.8761317395238284, 0.4820717529569126]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.3521345323554838, 0.935949395599348]
          position: [0.6285159920034178, 1.703919639912294, -0.224286641035037]
    - primitive_poses:
        - orientation: [0, 0, 0.3521345323554838, 0.935949395599348]
          position: [-0.04828629601759482, 1.110675455002301, -0.224286641035037]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.3521345323554838, 0.935949395599348]
          position: [1.74908834127785, 0.4255153180948262, -0.224286641035037]
      id: table_leg_right_back
    - primitive_poses:
        - orientation: [0, 0, 0.3521345323554838, 0.935949395599348]
          position: [1.072286053256837, -0.1677288668151672, -0.224286641035037]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
    - primitive_poses:
        - orientation: [0, 0, 0.3521345323554838, 0.935949395599348]
          position: [0.8504010226301275, 0.7680953865485638, 0.125713358964963]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: panda