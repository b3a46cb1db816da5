robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
world:
  collision_objects:
    - primitive_poses:
        - position: [0.7765116930745688, -0.8478636482100134, 0.1633149250533452]
          orientation: [0, 0, -0.407754834362522, 0.913091449447421]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - position: [0.7053013238369026, -0.6431068311285723, 0.1633149250533452]
          orientation: [0, 0, -0.407754834362522, 0.913091449447421]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
      primitive_poses:
        - position: [0.2230087676512346, -0.8068337413210175, 0.1633149250533452]
          orientation: [0, 0, -0.407754834362522, 0.913091449447421]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.8308671585868141, -0.9334347768188721, 0.08331492505334512]
          orientation: [0, 0, -0.407754834362522, 0.913091449447421]
      id: shelf_bottom
    - primitive_poses:
        - position: [0.8308671585868141, -0.9334347768188721, 0.3833149250533452]
          orientation: [0, 0, -0.407754834362522, 0.913091449447421]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: side_left
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.407754834362522, 0.913091449447421]
          position: [0.4585497058595459, -1.267170771872865, 0.233314925053345]
    - primitive_poses:
        - position: [1.203184611314082, -0.5996987817648798, 0.233314925053345]
          orientation: [0, 0, -0.407754834362522, 0.913091449447421]
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      id: side_right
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
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
name: ""