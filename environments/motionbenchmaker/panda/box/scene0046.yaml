fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: panda
name: ""
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.07546580391906552, 0.9971483903807142]
          position: [0.5671042477046325, 0.1859287092883891, -0.4101575609161636]
      id: Can1
    - primitive_poses:
        - position: [0.5868953652183089, 0.05592514823002561, -0.5201575609161637]
          orientation: [0, 0, 0.07546580391906552, 0.9971483903807142]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
      primitive_poses:
        - position: [0.9329088039255031, 0.1086005716647035, -0.1601575609161636]
          orientation: [0, 0, 0.07546580391906552, 0.9971483903807142]
    - id: side_cap
      primitive_poses:
        - position: [0.6857563477060786, 0.07097526921136216, 0.3898424390838365]
          orientation: [-0.02889668520253419, 0.3818190708992845, 0.06971419615441668, 0.9211509700024509]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - id: side_front
      primitive_poses:
        - orientation: [0, 0, 0.07546580391906552, 0.9971483903807142]
          position: [0.2408819265111145, 0.003249724795347672, -0.2601575609161637]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
    - primitive_poses:
        - position: [0.6395707886529868, -0.2900882904771688, -0.1601575609161636]
          orientation: [0, 0, 0.07546580391906552, 0.9971483903807142]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
    - id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.534219941783631, 0.40193858693722, -0.1601575609161636]
          orientation: [0, 0, 0.07546580391906552, 0.9971483903807142]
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