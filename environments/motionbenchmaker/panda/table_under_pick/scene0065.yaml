name: ""
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - position: [0.7206264640704024, -0.5770115560514004, 0.2615753835767934]
          orientation: [0, 0, -0.4199602544605054, 0.9075424974476225]
      id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
      primitive_poses:
        - position: [0.9944171327314546, -0.254610027810083, 0.3115753835767934]
          orientation: [0, 0, 0.1693350595936516, 0.9855585409261159]
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
      primitive_poses:
        - position: [0.9249999336719459, -0.9017302538256593, 0.3115753835767934]
          orientation: [0, 0, -0.7633467855556116, 0.6459889201696227]
    - primitive_poses:
        - orientation: [0, 0, -0.5443408474534397, 0.8388641378636181]
          position: [0.6061073517929583, -0.7780428367221094, 0.3615753835767934]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.1835189746038474, 0.9830161677003855]
          position: [0.6457867971320658, -0.2125337529031475, 0.3615753835767934]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - orientation: [0, 0, -0.7383365708671319, 0.6744324340659821]
          position: [0.3381120386664038, -0.6188182966956102, 0.3615753835767934]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, -0.2878035841021861, 0.9576894574850117]
          position: [0.9710528764994214, -0.5156287158139541, 0.3615753835767934]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, -0.4199602544605053, 0.9075424974476224]
          position: [1.729069656647652, -0.5145336531556131, -0.1884246164232066]
    - id: table_leg_left_front
      primitive_poses:
        - position: [1.146529564235409, 0.1715035475356738, -0.1884246164232066]
          orientation: [0, 0, -0.4199602544605053, 0.9075424974476224]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
      primitive_poses:
        - position: [0.4332216108974432, -1.614887161045403, -0.1884246164232066]
          orientation: [0, 0, -0.4199602544605053, 0.9075424974476224]
    - id: table_leg_right_front
      primitive_poses:
        - position: [-0.1493184815147987, -0.9288499603541164, -0.1884246164232066]
          orientation: [0, 0, -0.4199602544605053, 0.9075424974476224]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.7898755875664266, -0.7216918067548647, 0.1615753835767934]
          orientation: [0, 0, -0.4199602544605053, 0.9075424974476224]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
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