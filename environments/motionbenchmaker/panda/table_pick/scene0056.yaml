robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8417792277605829, 0.3889026846958206, 0.3531477018818378]
          orientation: [0, 0, 0.1813633053126737, 0.9834161639336939]
      id: Can1
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [0.5603531024543735, 0.6634309968517542, 0.4031477018818377]
          orientation: [0, 0, 0.3262255428218619, 0.9452919629461479]
      id: Cube
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, 0.7727665016207277, 0.6346904237286566]
          position: [1.229796646035808, 0.4907184425158457, 0.4031477018818377]
      id: Object1
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - position: [1.078594933804748, 0.3124953814685335, 0.4531477018818378]
          orientation: [0, 0, 0.135065200729313, 0.9908367128603736]
      id: Object2
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.2277600472920855, 0.973717290006451]
          position: [0.5358949986898819, 0.5002405435198709, 0.4531477018818378]
      id: Object3
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.804255333062036, 0.5942839045786731]
          position: [0.6359297444200841, 0.09245184280592178, 0.4531477018818378]
      id: Object4
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
      primitive_poses:
        - position: [0.9290887207734214, 0.6305052415655346, 0.4531477018818378]
          orientation: [0, 0, -0.2821944479802681, 0.959357229361989]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, 0.1813633053126737, 0.9834161639336939]
          position: [1.109477534444949, 1.415700534876331, -0.09685229811816226]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      primitive_poses:
        - position: [0.2686843017700372, 1.094660444096267, -0.09685229811816226]
          orientation: [0, 0, 0.1813633053126737, 0.9834161639336939]
    - primitive_poses:
        - position: [1.715886594807293, -0.1724644601762791, -0.09685229811816226]
          orientation: [0, 0, 0.1813633053126737, 0.9834161639336939]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
      primitive_poses:
        - position: [0.8750933621323816, -0.4935045509563439, -0.09685229811816226]
          orientation: [0, 0, 0.1813633053126737, 0.9834161639336939]
    - primitive_poses:
        - position: [0.9922854482886653, 0.4610979919599937, 0.2531477018818377]
          orientation: [0, 0, 0.1813633053126737, 0.9834161639336939]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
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