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
name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [0.4684983869224407, 0.7945956550257203, 0.3052725555473584]
          orientation: [0, 0, 0.4564794499499839, 0.8897339556144636]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.2824331483226881, 0.9592869835083422]
          position: [0.1176079880593143, 1.016667558160163, 0.3552725555473584]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitive_poses:
        - position: [0.8238362178533635, 1.308937448290512, 0.3552725555473584]
          orientation: [0, 0, 0.8802904186213737, 0.4744352209558294]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.3191793279617003, 0.9476943371160964]
          position: [0.7615108094652867, 0.7877069821484478, 0.4052725555473584]
    - primitive_poses:
        - position: [0.1413076935721944, 0.7611371382104757, 0.4052725555473584]
          orientation: [0, 0, 0.1175182087103976, 0.9930707279048655]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.8315068150000529, 0.5555145512121782]
          position: [0.537126500748363, 0.4814441696885953, 0.4052725555473584]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
      primitive_poses:
        - position: [0.3754310773684639, 1.110942502674829, 0.4052725555473584]
          orientation: [0, 0, 0.7986061176808806, 0.6018540261580638]
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.207002324410647, 1.82816820441356, -0.1447274444526416]
          orientation: [0, 0, 0.4564794499499839, 0.8897339556144636]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.4564794499499839, 0.8897339556144636]
          position: [-0.3179253967814013, 1.097106724424275, -0.1447274444526416]
    - id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.4564794499499839, 0.8897339556144636]
          position: [1.587896231057073, 0.8366380643841348, -0.1447274444526416]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.062968509865025, 0.1055765843948502, -0.1447274444526416]
          orientation: [0, 0, 0.4564794499499839, 0.8897339556144636]
      id: table_leg_right_front
    - id: table_top
      primitive_poses:
        - orientation: [0, 0, 0.4564794499499839, 0.8897339556144636]
          position: [0.6349854171378362, 0.9668723944042048, 0.2052725555473583]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]