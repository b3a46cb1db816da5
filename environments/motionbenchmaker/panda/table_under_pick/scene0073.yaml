world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.5229152515351004, 0.8523846782480212]
          position: [0.2158974058483451, 0.8601595555387898, 0.394024918097562]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.7616664026549487, 0.647969359666543]
          position: [-0.1851204273204606, 1.01844848415823, 0.4440249180975619]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitive_poses:
        - orientation: [0, 0, 0.3650286670386257, 0.930996279391064]
          position: [0.4406525660599867, 1.378533586664357, 0.4440249180975619]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.9630829698739318, 0.2692047420436855]
          position: [0.4245829576545654, 0.936216837389277, 0.494024918097562]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [0.004530413715780612, 0.6520860860775902, 0.494024918097562]
          orientation: [0, 0, 0.2619053313565867, 0.9650935692496332]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.4416017481812361, 0.897211176927303]
          position: [0.4625408417719744, 0.6151208349459136, 0.494024918097562]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
      primitive_poses:
        - position: [0.1066871058089206, 1.166083893123684, 0.494024918097562]
          orientation: [0, 0, 0.2062056555029402, 0.9785086753006346]
    - primitive_poses:
        - orientation: [0, 0, 0.5229152515351004, 0.8523846782480212]
          position: [-0.2051696220840224, 1.804781073575098, -0.05597508190243808]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
    - id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.5229152515351004, 0.8523846782480212]
          position: [-0.6129769735655911, 1.002476166399784, -0.05597508190243808]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.310295202580459, 1.034478298554357, -0.05597508190243808]
          orientation: [0, 0, 0.5229152515351004, 0.8523846782480212]
      id: table_leg_right_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
      primitive_poses:
        - position: [0.9024878510988897, 0.2321733913790435, -0.05597508190243808]
          orientation: [0, 0, 0.5229152515351004, 0.8523846782480212]
    - primitive_poses:
        - position: [0.3486591145074338, 1.018477232477071, 0.2940249180975619]
          orientation: [0, 0, 0.5229152515351004, 0.8523846782480212]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
robot_model_name: panda
name: ""