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
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.8108989528363041, 0.4966893176402288, 0.3082623123477984]
          orientation: [0, 0, 0.1665518361600886, 0.9860327002040566]
      id: Can1
    - primitive_poses:
        - position: [0.592234249645142, 0.9479444870568114, 0.3582623123477983]
          orientation: [0, 0, 0.7122741685087779, 0.7019013526665476]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.608992451912804, 0.7931760167284631]
          position: [1.342948823129928, 0.6691817876690277, 0.3582623123477983]
    - id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - position: [1.069583719746971, 0.3769830653970482, 0.4082623123477984]
          orientation: [0, 0, -0.1404604005704232, 0.9900862971840365]
    - primitive_poses:
        - orientation: [0, 0, 0.7866466526762146, 0.6174034692430123]
          position: [0.5937629501719357, 0.642875129567385, 0.4082623123477984]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - primitive_poses:
        - position: [0.6399985567234783, 0.1490184667559002, 0.4082623123477984]
          orientation: [0, 0, -0.5598529968936001, 0.8285919513664457]
      id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.6765865810663587, 0.7363630886464474]
          position: [0.8461685439351717, 0.7087579817948813, 0.4082623123477984]
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.1665518361600886, 0.9860327002040566]
          position: [1.111835430230629, 1.513645006897274, -0.1417376876522017]
      id: table_leg_left_back
    - id: table_leg_left_front
      primitive_poses:
        - position: [0.261766555661563, 1.218039004778098, -0.1417376876522017]
          orientation: [0, 0, 0.1665518361600886, 0.9860327002040566]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.1665518361600886, 0.9860327002040566]
          position: [1.670202323122407, -0.09204064506651596, -0.1417376876522017]
    - id: table_leg_right_front
      primitive_poses:
        - position: [0.8201334485533409, -0.3876466471856925, -0.1417376876522017]
          orientation: [0, 0, 0.1665518361600886, 0.9860327002040566]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - position: [0.965984439391985, 0.5629991798557908, 0.2082623123477983]
          orientation: [0, 0, 0.1665518361600886, 0.9860327002040566]
robot_model_name: panda
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []