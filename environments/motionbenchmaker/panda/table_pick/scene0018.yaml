world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.429699764930775, 0.9029718223834212]
          position: [0.6610046706935239, -0.6352362571097154, 0.20795965600055]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, -0.3063310270628619, 0.9519250505468444]
          position: [0.8207662663746164, -0.3094510939182432, 0.2579596560005499]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.2090277963880174, 0.977909699480054]
          position: [0.9459710499437054, -1.055496155349767, 0.2579596560005499]
    - primitive_poses:
        - position: [0.671870629231297, -0.8952271441851973, 0.30795965600055]
          orientation: [0, 0, 0.3085092357244031, 0.9512213472545413]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
    - primitive_poses:
        - position: [0.7246341548221698, -0.3122797864112727, 0.30795965600055]
          orientation: [0, 0, -0.1710452498849338, 0.9852631742289979]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitive_poses:
        - orientation: [-0, -0, -0.8727039145204708, 0.4882498106304261]
          position: [0.263879060773542, -0.6077238644839033, 0.30795965600055]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - position: [0.8661076033681754, -0.6195872872437798, 0.30795965600055]
          orientation: [0, 0, -0.5442704972157087, 0.8389097841011066]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - position: [1.720037800900235, -0.6065037660386744, -0.2420403439994501]
          orientation: [0, 0, -0.429699764930775, 0.9029718223834212]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
      primitive_poses:
        - position: [1.152393199267048, 0.09190843763241097, -0.2420403439994501]
          orientation: [0, 0, -0.429699764930775, 0.9029718223834212]
    - primitive_poses:
        - position: [0.4008147495215179, -1.678721346901359, -0.2420403439994501]
          orientation: [0, 0, -0.429699764930775, 0.9029718223834212]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
    - id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, -0.429699764930775, 0.9029718223834212]
          position: [-0.1668298521116682, -0.9803091432302738, -0.2420403439994501]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      primitive_poses:
        - orientation: [0, 0, -0.429699764930775, 0.9029718223834212]
          position: [0.7766039743942833, -0.7934064546344742, 0.1079596560005499]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
robot_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: panda