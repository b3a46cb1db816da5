robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.2328508799966466, 0.9725124511721108]
          position: [0.8440591439557467, -0.3845316249653828, 0.3041815358687993]
      id: Can1
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.3942086486428859, 0.91902096893115]
          position: [1.000063523429915, -0.006742262549243261, 0.3541815358687992]
    - primitive_poses:
        - position: [1.406729860042956, -0.5305039878838453, 0.3541815358687992]
          orientation: [0, 0, 0.2636726880388321, 0.9646122089121497]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - position: [0.9306811664194319, -0.5307098793857747, 0.4041815358687992]
          orientation: [0, 0, -0.793011609423525, 0.6092065227158282]
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
      primitive_poses:
        - orientation: [0, 0, -0.3879732949929289, 0.9216706149011857]
          position: [0.685017803518262, -0.08691096790613312, 0.4041815358687992]
    - id: Object4
      primitive_poses:
        - position: [0.604828427788919, -0.4656910267789593, 0.4041815358687992]
          orientation: [0, 0, -0.7985167900598041, 0.6019725375734231]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.2574081582873472, 0.966302768311835]
          position: [1.175961522244661, -0.2148708619012367, 0.4041815358687992]
    - id: table_leg_left_back
      primitive_poses:
        - position: [1.844644398423204, 0.1052470400795832, -0.1458184641312008]
          orientation: [0, 0, -0.2328508799966466, 0.9725124511721108]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.042239556590586, 0.5128577241932024, -0.1458184641312008]
          orientation: [0, 0, -0.2328508799966466, 0.9725124511721108]
      id: table_leg_left_front
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - position: [1.07471310620859, -1.410406550048694, -0.1458184641312008]
          orientation: [0, 0, -0.2328508799966466, 0.9725124511721108]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.2723082643759724, -1.002795865935074, -0.1458184641312008]
          orientation: [0, 0, -0.2328508799966466, 0.9725124511721108]
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - position: [1.058476331399588, -0.4487744129277456, 0.2041815358687992]
          orientation: [0, 0, -0.2328508799966466, 0.9725124511721108]
      id: table_top