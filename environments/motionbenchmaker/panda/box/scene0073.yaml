world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5157868053015925, 0.1878108166886694, -0.4181634645241579]
          orientation: [0, 0, 0.1349241861733487, 0.9908559249383634]
    - id: base
      primitive_poses:
        - orientation: [0, 0, 0.1349241861733487, 0.9908559249383634]
          position: [0.5282982373052538, 0.1427219406976269, -0.528163464524158]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - id: side_back
      primitive_poses:
        - position: [0.8655550620950754, 0.2363052411987715, -0.1681634645241579]
          orientation: [0, 0, 0.1349241861733487, 0.9908559249383634]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - orientation: [-0.05166395283141447, 0.3794096167678416, 0.1246409723661278, 0.9153380832728086]
          position: [0.6246573301023457, 0.1694600265550968, 0.3818365354758422]
    - primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1349241861733487, 0.9908559249383634]
          position: [0.1910414125154323, 0.04913864019648238, -0.268163464524158]
      id: side_front
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.1349241861733487, 0.9908559249383634]
          position: [0.6218815378063984, -0.1945348840921947, -0.1681634645241579]
    - id: side_right
      primitive_poses:
        - orientation: [0, 0, 0.1349241861733487, 0.9908559249383634]
          position: [0.4347149368041093, 0.4799787654874487, -0.1681634645241579]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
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