robot_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.5508542712629367, 0.8346014449013246]
          position: [0.4682248339651525, -0.7909708484377108, 0.2335148670589934]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [0.7571039781596539, -0.5076571076294125, 0.2835148670589934]
          orientation: [0, 0, 0.06560153489778811, 0.9978458992344731]
      id: Cube
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.3768868527433756, 0.9262593050702341]
          position: [0.7085549215430632, -1.156019658257571, 0.2835148670589934]
    - primitive_poses:
        - orientation: [0, 0, -0.8359591849091917, 0.5487916190740886]
          position: [0.3311306789762423, -1.074762042891386, 0.3335148670589934]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitive_poses:
        - position: [0.6717040056239931, -0.5284054902198448, 0.3335148670589934]
          orientation: [0, 0, -0.73203590975418, 0.6812660470259544]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - primitive_poses:
        - orientation: [-0, -0, -0.9329034815911831, 0.3601264972687361]
          position: [0.1775849232516861, -0.8005875504919575, 0.3335148670589934]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [-0, -0, -0.9430693415633571, 0.3325961770725214]
          position: [0.7904340168092558, -0.8863522203892654, 0.3335148670589934]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
      primitive_poses:
        - position: [1.498026978082231, -1.05984425948911, -0.2164851329410066]
          orientation: [0, 0, -0.5508542712629368, 0.8346014449013246]
    - id: table_leg_left_front
      primitive_poses:
        - position: [1.144219748785749, -0.2323054721821059, -0.2164851329410066]
          orientation: [0, 0, -0.5508542712629368, 0.8346014449013246]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [-0.06510184238655467, -1.728146803715798, -0.2164851329410066]
          orientation: [0, 0, -0.5508542712629368, 0.8346014449013246]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.4189090716830366, -0.9006080164087937, -0.2164851329410066]
          orientation: [0, 0, -0.5508542712629368, 0.8346014449013246]
      id: table_leg_right_front
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.5508542712629368, 0.8346014449013246]
          position: [0.539558953199597, -0.9802261379489521, 0.1335148670589933]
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