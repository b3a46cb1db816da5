world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.5172657003144359, 0.8558248625029634]
          position: [0.5454663581546345, -0.7719062403983554, 0.2588955967799599]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - primitive_poses:
        - position: [0.9202628835328982, -0.4384306917909149, 0.3088955967799599]
          orientation: [0, 0, -0.7663955539942897, 0.6423689397984508]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
      primitive_poses:
        - orientation: [0, 0, -0.8046391289933098, 0.5937641552779082]
          position: [0.7812953045186842, -1.086560900015995, 0.3088955967799599]
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.3930133980665462, -1.090992060337884, 0.3588955967799599]
          orientation: [0, 0, -0.2593300757401694, 0.9657887511338067]
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.6169918359428883, -0.5400633548825252, 0.3588955967799599]
          orientation: [0, 0, -0.7048451645635336, 0.7093611872603441]
    - primitive_poses:
        - position: [0.23507708835728, -0.6198326421906928, 0.3588955967799599]
          orientation: [0, 0, -0.6457952378654033, 0.7635106487471981]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
    - primitive_poses:
        - orientation: [0, 0, -0.5565095054095345, 0.8308412425902046]
          position: [0.8697155334950785, -0.9019650476733212, 0.3588955967799599]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
    - primitive_poses:
        - position: [1.587999157470664, -0.9429000338987807, -0.1911044032200401]
          orientation: [0, 0, -0.5172657003144359, 0.8558248625029634]
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [1.169614005969875, -0.1460601095703987, -0.1911044032200401]
          orientation: [0, 0, -0.5172657003144359, 0.8558248625029634]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.08285707818372061, -1.733183097844716, -0.1911044032200401]
          orientation: [0, 0, -0.5172657003144359, 0.8558248625029634]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
    - primitive_poses:
        - position: [-0.3355280733170687, -0.9363431735163339, -0.1911044032200401]
          orientation: [0, 0, -0.5172657003144359, 0.8558248625029634]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
    - primitive_poses:
        - position: [0.626235542076798, -0.9396216037075573, 0.1588955967799599]
          orientation: [0, 0, -0.5172657003144359, 0.8558248625029634]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
robot_model_name: panda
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
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]