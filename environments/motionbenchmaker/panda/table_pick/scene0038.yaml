world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.3442083110811171, 0.9388933052177361]
          position: [0.8013500355037302, -0.4643793088294496, 0.3822820120789534]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.4331319174643302, 0.9013305398540941]
          position: [1.005384151508123, -0.07345303493231997, 0.4322820120789533]
      id: Cube
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, -0.7498665337152328, 0.6615891335367454]
          position: [1.259188826019007, -0.8356145104886865, 0.4322820120789533]
      id: Object1
    - primitive_poses:
        - orientation: [0, 0, -0.667147509091631, 0.7449256346192094]
          position: [0.8433108711835638, -0.8814625569200465, 0.4822820120789534]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - id: Object3
      primitive_poses:
        - position: [0.8435480684057978, -0.1606809030747669, 0.4822820120789534]
          orientation: [0, 0, -0.3940287092022298, 0.9190981320427239]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitive_poses:
        - orientation: [0, 0, -0.5522725516745713, 0.8336636184138407]
          position: [0.5016483710560753, -0.5517264418728383, 0.4822820120789534]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
    - primitive_poses:
        - position: [1.163629969501955, -0.4456536784068048, 0.4822820120789534]
          orientation: [0, 0, 0.2551607743837344, 0.9668986395770206]
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.869403329519965, -0.2462599442785849, -0.06771798792104669]
          orientation: [0, 0, -0.3442083110811171, 0.9388933052177361]
      id: table_leg_left_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      primitive_poses:
        - position: [1.182666180071132, 0.3354548376952716, -0.06771798792104669]
          orientation: [0, 0, -0.3442083110811171, 0.9388933052177361]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.770608741347125, -1.543430115459714, -0.06771798792104669]
          orientation: [0, 0, -0.3442083110811171, 0.9388933052177361]
    - id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, -0.3442083110811171, 0.9388933052177361]
          position: [0.08387159189829191, -0.9617153334858571, -0.06771798792104669]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
      primitive_poses:
        - position: [0.9766374607091286, -0.6039876388822211, 0.2822820120789533]
          orientation: [0, 0, -0.3442083110811171, 0.9388933052177361]
name: ""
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
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]