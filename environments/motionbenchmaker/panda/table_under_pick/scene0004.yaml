fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [-0.1215643632492377, 0.8339742960297354, 0.335056531512598]
          orientation: [0, 0, 0.693967732583775, 0.720006101455074]
    - primitive_poses:
        - orientation: [0, 0, 0.9511413239542208, 0.3087558612668138]
          position: [-0.4882712162326054, 0.6866420742163248, 0.3850565315125979]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.5220341532066216, 0.8529245821793657]
          position: [0.02642030834688586, 1.399310835538756, 0.3850565315125979]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      primitive_poses:
        - position: [0.08611516801767052, 1.135119060349488, 0.435056531512598]
          orientation: [0, 0, 0.7540303626693973, 0.6568395634952705]
    - id: Object3
      primitive_poses:
        - position: [-0.3198325765792653, 0.5849387082699505, 0.435056531512598]
          orientation: [0, 0, 0.2148765663607032, 0.9766412141769537]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.6983790850899996, 0.715728058349577]
          position: [0.02194203756209748, 0.5694911366779299, 0.435056531512598]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [-0.3409049534276591, 1.094135737156231, 0.435056531512598]
          orientation: [0, 0, -0.01563941233545627, 0.9998776969118781]
    - id: table_leg_left_back
      primitive_poses:
        - position: [-0.8989963734713557, 1.53469593206235, -0.1149434684874021]
          orientation: [0, 0, 0.6939677325837749, 0.720006101455074]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.9321321885099175, 0.6353061290504796, -0.1149434684874021]
          orientation: [0, 0, 0.6939677325837749, 0.720006101455074]
      id: table_leg_left_front
    - primitive_poses:
        - position: [0.7998510322177319, 1.472106059211733, -0.1149434684874021]
          orientation: [0, 0, 0.6939677325837749, 0.720006101455074]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
    - primitive_poses:
        - position: [0.7667152171791701, 0.5727162561998629, -0.1149434684874021]
          orientation: [0, 0, 0.6939677325837749, 0.720006101455074]
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6939677325837749, 0.720006101455074]
          position: [-0.06614057814609277, 1.053706094131106, 0.2350565315125979]
      id: table_top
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
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""