fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.4701140988720822, -0.7322958622395581, 0.344513156551316]
          orientation: [0, 0, -0.5505781246845809, 0.8347836418011616]
      id: Can1
    - id: Cube
      primitive_poses:
        - position: [0.7462419065540815, -0.537061414055896, 0.394513156551316]
          orientation: [0, 0, -0.8395829932449849, 0.5432314400453929]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, -0.1976556338403888, 0.9802715187187446]
          position: [0.7201603344070659, -1.232172185017369, 0.394513156551316]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitive_poses:
        - orientation: [-0, -0, -0.9685916116017322, 0.2486569724233752]
          position: [0.3977352190303713, -0.9238759839142551, 0.444513156551316]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - primitive_poses:
        - orientation: [-0, -0, -0.9677324513864788, 0.2519799645478118]
          position: [0.6545549355422096, -0.4160096613892613, 0.444513156551316]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - primitive_poses:
        - position: [0.1742791201233848, -0.624351324712098, 0.444513156551316]
          orientation: [0, 0, -0.8291515115200117, 0.5590239448754228]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
      primitive_poses:
        - position: [0.7936743432140442, -0.9018884946350025, 0.444513156551316]
          orientation: [0, 0, -0.2517558844468816, 0.96779077007707]
    - primitive_poses:
        - orientation: [0, 0, -0.5505781246845809, 0.8347836418011616]
          position: [1.509077490952182, -0.9974008801263676, -0.105486843448684]
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.5505781246845809, 0.8347836418011616]
          position: [1.154722779438324, -0.1700963784899203, -0.105486843448684]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
    - id: table_leg_right_back
      primitive_poses:
        - position: [-0.05360878991666254, -1.666737557430322, -0.105486843448684]
          orientation: [0, 0, -0.5505781246845809, 0.8347836418011616]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, -0.5505781246845809, 0.8347836418011616]
          position: [-0.4079635014305207, -0.8394330557938745, -0.105486843448684]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
    - id: table_top
      primitive_poses:
        - position: [0.5505569947608309, -0.9184169679601213, 0.2445131565513159]
          orientation: [0, 0, -0.5505781246845809, 0.8347836418011616]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
name: ""
robot_model_name: panda