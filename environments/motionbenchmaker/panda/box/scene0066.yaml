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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
name: ""
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - position: [0.2613970333253515, -0.58530123211927, -0.3771272413589922]
          orientation: [0, 0, -0.5833929257955623, 0.8121900603502196]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, -0.5833929257955625, 0.8121900603502196]
          position: [0.2130862838864298, -0.6015792378673489, -0.4871272413589923]
      id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitive_poses:
        - position: [0.3248431697786151, -0.9332573927942011, -0.1271272413589922]
          orientation: [0, 0, -0.5833929257955625, 0.8121900603502196]
      id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: side_cap
      primitive_poses:
        - position: [0.2450168227127685, -0.6963444249893067, 0.4228727586410079]
          orientation: [0.2233875590085744, 0.3109964948327839, -0.5389297768248635, 0.7502891938002409]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      primitive_poses:
        - position: [0.1013293979942445, -0.2699010829404966, -0.2271272413589923]
          orientation: [0, 0, -0.5833929257955625, 0.8121900603502196]
      id: side_front
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.5833929257955625, 0.8121900603502196]
          position: [-0.1185918710404225, -0.7133361237595343, -0.1271272413589922]
      id: side_left
    - primitive_poses:
        - position: [0.5447644388132822, -0.4898223519751636, -0.1271272413589922]
          orientation: [0, 0, -0.5833929257955625, 0.8121900603502196]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]