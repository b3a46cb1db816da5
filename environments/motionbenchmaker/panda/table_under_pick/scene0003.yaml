fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
name: ""
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
      primitive_poses:
        - position: [0.8213055706906376, -0.4106540488398955, 0.3383988771550368]
          orientation: [0, 0, -0.2481832730549204, 0.9687130963168334]
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.5958909158383298, 0.803065387388447]
          position: [1.011255504325124, 0.004252862922804579, 0.3883988771550367]
      id: Cube
    - primitive_poses:
        - orientation: [0, 0, -0.0814262253240374, 0.9966793716283482]
          position: [1.29108230590313, -0.584404164065893, 0.3883988771550367]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitive_poses:
        - position: [0.9417348189261382, -0.7548380697736085, 0.4383988771550368]
          orientation: [0, 0, -0.7426783929073749, 0.6696482693985841]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [0.8216414871652535, -0.159488734086542, 0.4383988771550368]
          orientation: [0, 0, 0.2831736646398057, 0.9590686501259765]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.4704647576964293, -0.475686614587108, 0.4383988771550368]
          orientation: [0, 0, -0.1003917574306501, 0.9949479860977585]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [1.069275997295957, -0.4023575102298034, 0.4383988771550368]
          orientation: [0, 0, -0.1880809162254996, 0.9821535363433646]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - position: [1.811075411727624, 0.03292294919505535, -0.1116011228449633]
          orientation: [0, 0, -0.2481832730549204, 0.9687130963168336]
    - primitive_poses:
        - orientation: [0, 0, -0.2481832730549204, 0.9687130963168336]
          position: [1.02194629837128, 0.465676045606196, -0.1116011228449633]
      id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.9936528962843584, -1.457654264922484, -0.1116011228449633]
          orientation: [0, 0, -0.2481832730549204, 0.9687130963168336]
    - primitive_poses:
        - position: [0.2045237829280141, -1.024901168511343, -0.1116011228449633]
          orientation: [0, 0, -0.2481832730549204, 0.9687130963168336]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [1.007799597327819, -0.4959891096581438, 0.2383988771550367]
          orientation: [0, 0, -0.2481832730549204, 0.9687130963168336]
      id: table_top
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
robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]