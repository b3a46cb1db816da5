world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.6391468400688218, 0.7690847266914351]
          position: [0.3273657672911676, -0.507950898160258, -0.3946823901513187]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - id: base
      primitive_poses:
        - orientation: [0, 0, -0.6391468400688221, 0.7690847266914351]
          position: [0.1356575194121921, -0.543632623302845, -0.5046823901513188]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - position: [0.1997014411932198, -0.887723274269862, -0.1446823901513187]
          orientation: [0, 0, -0.6391468400688221, 0.7690847266914351]
      id: side_back
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - orientation: [0.2447363451593363, 0.2944909891255372, -0.5904344201755267, 0.7104691225900689]
          position: [0.1539557827782, -0.6419442378648499, 0.4053176098486814]
      id: side_cap
    - primitive_poses:
        - position: [0.07161359763116443, -0.199541972335828, -0.2446823901513188]
          orientation: [0, 0, -0.6391468400688221, 0.7690847266914351]
      id: side_front
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
    - primitive_poses:
        - position: [-0.2084331315548249, -0.6076765450838727, -0.1446823901513187]
          orientation: [0, 0, -0.6391468400688221, 0.7690847266914351]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
    - primitive_poses:
        - orientation: [0, 0, -0.6391468400688221, 0.7690847266914351]
          position: [0.4797481703792092, -0.4795887015218173, -0.1446823901513187]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
robot_model_name: panda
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