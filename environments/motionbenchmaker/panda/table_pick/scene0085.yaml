robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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
name: ""
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.8843548816332091, -0.04898551019908907, 0.2190139153203225]
          orientation: [0, 0, -0.1269397746992708, 0.9919104261974961]
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - orientation: [0, 0, -0.6435783604382727, 0.7653802283673029]
          position: [0.8107782170187087, 0.3884929194483778, 0.2690139153203224]
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, -0.5226287484211912, 0.8525603740050902]
          position: [1.311064290099448, -0.2699064169009009, 0.2690139153203224]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
      primitive_poses:
        - position: [0.9485361402550417, -0.2000096036295635, 0.3190139153203225]
          orientation: [0, 0, -0.7646701143066357, 0.644421924119809]
    - id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.5793782382622455, 0.8150588058711693]
          position: [0.7315264908843446, 0.1279263766947762, 0.3190139153203225]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.6528755759277159, -0.240047285220523, 0.3190139153203225]
          orientation: [0, 0, -0.2389221409530618, 0.9710387276326342]
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.6871241546677599, 0.7265400168415477]
          position: [1.052797914992714, 0.008802332304043592, 0.3190139153203225]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1269397746992708, 0.9919104261974961]
          position: [1.716509410281865, 0.5830896764281901, -0.2309860846796776]
      id: table_leg_left_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1269397746992708, 0.9919104261974961]
          position: [0.8455140818031279, 0.8097328712702524, -0.2309860846796776]
      id: table_leg_left_front
    - id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, -0.1269397746992708, 0.9919104261974961]
          position: [1.288405597802414, -1.062123721809424, -0.2309860846796776]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.4174102693236771, -0.8354805269673621, -0.2309860846796776]
          orientation: [0, 0, -0.1269397746992708, 0.9919104261974961]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [1.066959839802771, -0.126195425269586, 0.1190139153203224]
          orientation: [0, 0, -0.1269397746992708, 0.9919104261974961]
      id: table_top