robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.002269029846756049, 0.999997425748464]
          position: [0.8852697748005781, 0.163315251492767, 0.3737086147782515]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [0.6933546234175926, 0.6489877269796511, 0.4237086147782514]
          orientation: [0, 0, -0.5970025443020028, 0.8022393421522875]
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - position: [1.394403228545823, 0.1176347861813072, 0.4237086147782514]
          orientation: [0, 0, 0.5526415746012641, 0.8334190362730117]
    - id: Object2
      primitive_poses:
        - position: [0.9888201909097312, -0.01470649812491887, 0.4737086147782514]
          orientation: [0, 0, 0.3395831313296278, 0.9405760452596934]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [0.6415388563675938, 0.4240364626224902, 0.4737086147782514]
          orientation: [0, 0, -0.4236604064039459, 0.9058210971519948]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, -0.4880277438190959, 0.8728281166775295]
          position: [0.6740706620920716, -0.002972576655486447, 0.4737086147782514]
      id: Object4
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
      primitive_poses:
        - position: [1.126964821084443, 0.4305563716923793, 0.4737086147782514]
          orientation: [0, 0, 0.3648069547943129, 0.9310831787406001]
    - primitive_poses:
        - position: [1.535920157634104, 1.001096395583303, -0.07629138522174858]
          orientation: [0, 0, -0.002269029846756049, 0.999997425748464]
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [0.6359294249277053, 1.005180638793567, -0.07629138522174858]
          orientation: [0, 0, -0.002269029846756049, 0.999997425748464]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [1.528205476014715, -0.6988860995287828, -0.07629138522174858]
          orientation: [0, 0, -0.002269029846756049, 0.999997425748464]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.6282147433083169, -0.6948018563185183, -0.07629138522174858]
          orientation: [0, 0, -0.002269029846756049, 0.999997425748464]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.002269029846756049, 0.999997425748464]
          position: [1.08206745047121, 0.1531472696323922, 0.2737086147782514]
      id: table_top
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
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""