world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.4228281445747597, 0.9062098874739042]
          position: [0.2284654003718797, 0.5447396756566335, -0.3947246428637353]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4228281445747597, 0.9062098874739042]
          position: [0.3569143358281635, 0.4370595677322561, -0.5047246428637354]
      id: base
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.4228281445747597, 0.9062098874739042]
          position: [0.5817657879369896, 0.7052792994533807, -0.1447246428637353]
    - id: side_cap
      primitive_poses:
        - position: [0.4211576078592567, 0.5136937767954346, 0.4052753571362647]
          orientation: [-0.1619055407089043, 0.3469977193092838, 0.3906024010836227, 0.837143322824486]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitive_poses:
        - position: [0.1320628837193372, 0.1688398360111312, -0.2447246428637354]
          orientation: [0, 0, 0.4228281445747597, 0.9062098874739042]
      id: side_front
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.6251340675492884, 0.2122081156234298, -0.1447246428637353]
          orientation: [0, 0, 0.4228281445747597, 0.9062098874739042]
    - id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4228281445747597, 0.9062098874739042]
          position: [0.08869460410703861, 0.6619110198410822, -0.1447246428637353]
name: ""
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
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world