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
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.4038563190780209, 0.830455517672548, 0.2667307716917047]
          orientation: [0, 0, 0.5013930800605205, 0.8652196133164253]
    - primitive_poses:
        - orientation: [0, 0, 0.1194906133092842, 0.9928353304203931]
          position: [0.0481152486435179, 0.9307689267105332, 0.3167307716917046]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitive_poses:
        - orientation: [0, 0, 0.1228964133001529, 0.9924195038379475]
          position: [0.7135097468944955, 1.282615361921313, 0.3167307716917046]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - orientation: [0, 0, 0.1603041994713443, 0.9870676590952878]
          position: [0.6951714311872095, 0.8364887286975067, 0.3667307716917046]
      id: Object2
    - id: Object3
      primitive_poses:
        - position: [0.06933569488131394, 0.8315642603057872, 0.3667307716917046]
          orientation: [0, 0, 0.5433277350941877, 0.8395206800772809]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitive_poses:
        - position: [0.4832420292199076, 0.4840237551589863, 0.3667307716917046]
          orientation: [0, 0, 0.5389344504770233, 0.8423477061695064]
      id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.2616360813616322, 0.9651665975000012]
          position: [0.3812270065647723, 1.050590608474564, 0.3667307716917046]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
      primitive_poses:
        - position: [0.006480020530107627, 1.837596946703029, -0.1832692283082954]
          orientation: [0, 0, 0.5013930800605205, 0.8652196133164253]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.4410089421512565, 1.056729718373937, -0.1832692283082954]
          orientation: [0, 0, 0.5013930800605205, 0.8652196133164253]
      id: table_leg_left_front
    - primitive_poses:
        - position: [1.481451451818391, 0.9923400171937856, -0.1832692283082954]
          orientation: [0, 0, 0.5013930800605205, 0.8652196133164253]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
      primitive_poses:
        - position: [1.033962489137026, 0.2114727888646944, -0.1832692283082954]
          orientation: [0, 0, 0.5013930800605205, 0.8652196133164253]
    - primitive_poses:
        - position: [0.5202212548335672, 1.024534867783862, 0.1667307716917046]
          orientation: [0, 0, 0.5013930800605205, 0.8652196133164253]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]