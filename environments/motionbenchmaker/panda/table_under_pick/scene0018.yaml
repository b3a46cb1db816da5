world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.5894304692960484, -0.7347719611053382, 0.3484508980476995]
          orientation: [0, 0, -0.4924228872761293, 0.8703560766069486]
    - primitive_poses:
        - orientation: [0, 0, -0.4338299352636677, 0.9009947764938052]
          position: [0.9430118451179278, -0.4610173875971398, 0.3984508980476995]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - primitive_poses:
        - position: [0.8679066374452075, -1.162683913651852, 0.3984508980476995]
          orientation: [0, 0, -0.8191826385315046, 0.5735327407642586]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
    - id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - orientation: [-0, -0, -0.8995946083245916, 0.4367259331357879]
          position: [0.5185797075287557, -0.9029368834425251, 0.4484508980476995]
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - orientation: [0, 0, -0.6286723299197917, 0.777670303916268]
          position: [0.5576167084046204, -0.4049148004502493, 0.4484508980476995]
    - primitive_poses:
        - position: [0.248762518827454, -0.7062618539585861, 0.4484508980476995]
          orientation: [0, 0, -0.7561993339496649, 0.6543413232664458]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - primitive_poses:
        - orientation: [0, 0, -0.6635733118206143, 0.7481112616712984]
          position: [0.8457762625023927, -0.7883673453531388, 0.4484508980476995]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.642815791738249, -0.8457613563449158, -0.1015491019523005]
          orientation: [0, 0, -0.4924228872761293, 0.8703560766069486]
      id: table_leg_left_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.4924228872761293, 0.8703560766069486]
          position: [1.179280331582296, -0.0743115023829041, -0.1015491019523005]
      id: table_leg_left_front
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.4924228872761293, 0.8703560766069486]
          position: [0.185632734254449, -1.721328336639494, -0.1015491019523005]
    - primitive_poses:
        - orientation: [0, 0, -0.4924228872761293, 0.8703560766069486]
          position: [-0.2779027259015039, -0.949878482677482, -0.1015491019523005]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.6824565329183724, -0.8978199195111989, 0.2484508980476994]
          orientation: [0, 0, -0.4924228872761293, 0.8703560766069486]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
robot_model_name: panda
name: ""
robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world