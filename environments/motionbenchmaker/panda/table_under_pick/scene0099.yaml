fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
name: ""
robot_model_name: panda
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
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.9241497968921975, -0.1329663139207818, 0.3667529490747762]
          orientation: [0, 0, -0.124325856406109, 0.9922414431119513]
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [0.9030242012739541, 0.2276983518296741, 0.4167529490747761]
          orientation: [0, 0, -0.6290442434910097, 0.7773695001290079]
      id: Cube
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, -0.2783188418152133, 0.9604887413658936]
          position: [1.353649489334295, -0.2750934920704768, 0.4167529490747761]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitive_poses:
        - orientation: [0, 0, -0.7440217609507522, 0.6681553855442177]
          position: [1.133643150532005, -0.3621576196051078, 0.4667529490747762]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
      primitive_poses:
        - position: [0.7426123617952844, 0.1907777623192288, 0.4667529490747762]
          orientation: [0, 0, 0.329801823988789, 0.9440501876985502]
    - primitive_poses:
        - orientation: [0, 0, 0.2131832415472777, 0.9770122340704824]
          position: [0.5929811366955355, -0.3387589556173, 0.4667529490747762]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.3571617767581268, 0.9340425393005278]
          position: [1.090964157118328, 0.007453889313341344, 0.4667529490747762]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.740814565004358, 0.5360806828499122, -0.08324705092522386]
          orientation: [0, 0, -0.124325856406109, 0.9922414431119513]
      id: table_leg_left_back
    - primitive_poses:
        - position: [0.8686370184323601, 0.7581309637676606, -0.08324705092522386]
          orientation: [0, 0, -0.124325856406109, 0.9922414431119513]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.124325856406109, 0.9922414431119513]
          position: [1.321386256604166, -1.111365794008305, -0.08324705092522386]
      id: table_leg_right_back
    - id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.124325856406109, 0.9922414431119513]
          position: [0.4492087100321687, -0.8893155130905571, -0.08324705092522386]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.124325856406109, 0.9922414431119513]
          position: [1.095011637518263, -0.1766174151203225, 0.2667529490747761]
      id: table_top
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]