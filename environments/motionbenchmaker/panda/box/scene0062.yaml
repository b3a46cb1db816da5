robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.3906054758100885, 0.9205581797296543]
          position: [0.4137182253431794, -0.3835316827236807, -0.4023884725221453]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
      primitive_poses:
        - orientation: [0, 0, -0.3906054758100885, 0.9205581797296543]
          position: [0.381831183111277, -0.4143414691262934, -0.5123884725221454]
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.3906054758100885, 0.9205581797296543]
          position: [0.6250303366982989, -0.6660440151892127, -0.1523884725221453]
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.4513166555647118, -0.4862564822871276, 0.3976115274778548]
          orientation: [0.1495671269198345, 0.3524918380090996, -0.3608355751277467, 0.8503980634997595]
      id: side_cap
    - primitive_poses:
        - orientation: [0, 0, -0.3906054758100885, 0.9205581797296543]
          position: [0.1386320295242549, -0.1626389230633741, -0.2523884725221454]
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      id: side_front
    - primitive_poses:
        - orientation: [0, 0, -0.3906054758100885, 0.9205581797296543]
          position: [0.1301286370483575, -0.6575406227133155, -0.1523884725221453]
      id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.3906054758100885, 0.9205581797296543]
          position: [0.6335337291741964, -0.1711423155392714, -0.1523884725221453]
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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