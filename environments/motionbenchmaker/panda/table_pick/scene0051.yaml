world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.2827320629612773, 0.9591989264869202]
          position: [0.8393480595321835, -0.3663927196405934, 0.3267115137841338]
    - primitive_poses:
        - orientation: [0, 0, -0.1347882782272966, 0.9908744219387847]
          position: [1.002947625504002, -0.01396912533447076, 0.3767115137841337]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitive_poses:
        - orientation: [0, 0, 0.02450343997559985, 0.9996997456383402]
          position: [1.27995216025291, -0.5873096104979987, 0.3767115137841337]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
    - primitive_poses:
        - position: [0.921790243459702, -0.6848293843798744, 0.4267115137841337]
          orientation: [0, 0, -0.8232844306597201, 0.5676290568965794]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.769877477351967, 0.6381917187383203]
          position: [0.8001532228856572, -0.1010190423109874, 0.4267115137841337]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitive_poses:
        - position: [0.5062866339199747, -0.4123904236762893, 0.4267115137841337]
          orientation: [0, 0, -0.8478386777678431, 0.5302542564476737]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [1.073300808698383, -0.3066393288695124, 0.4267115137841337]
          orientation: [0, 0, -0.7932555296654329, 0.6088888770992725]
      id: Object5
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, -0.2827320629612773, 0.9591989264869203]
          position: [1.877554841316266, -0.02698448709361898, -0.1232884862158663]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.2827320629612773, 0.9591989264869203]
          position: [1.121442196283677, 0.4611688372029822, -0.1232884862158663]
    - primitive_poses:
        - orientation: [0, 0, -0.2827320629612773, 0.9591989264869203]
          position: [0.9554874509782416, -1.455197261044064, -0.1232884862158663]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, -0.2827320629612773, 0.9591989264869203]
          position: [0.199374805945653, -0.9670439367474628, -0.1232884862158663]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.2827320629612773, 0.9591989264869203]
          position: [1.038464823630959, -0.4970142119205411, 0.2267115137841337]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""
robot_model_name: panda