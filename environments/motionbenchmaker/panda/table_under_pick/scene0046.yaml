robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.5349384939049616, 0.7589166213123835, 0.3421730045157831]
          orientation: [0, 0, 0.447345519034529, 0.894361217070445]
      id: Can1
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
      primitive_poses:
        - position: [0.2096300975989341, 0.9457955563044571, 0.392173004515783]
          orientation: [0, 0, 0.27546577822494, 0.9613108784503211]
    - primitive_poses:
        - position: [0.8460019032494485, 1.208076772206374, 0.392173004515783]
          orientation: [0, 0, 0.871272455646003, 0.4907996618097691]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitive_poses:
        - position: [0.7301167359044421, 0.7652487616431447, 0.4421730045157831]
          orientation: [0, 0, 0.7842789205962918, 0.6204083934863512]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
    - primitive_poses:
        - orientation: [0, 0, 0.7983331348348733, 0.6022160790154343]
          position: [0.2199991759675864, 0.6356826816783805, 0.4421730045157831]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.5542899334887718, 0.8323236567784271]
          position: [0.6382337444608357, 0.5512779159693842, 0.4421730045157831]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.6495499930637355, 0.7603188847522474]
          position: [0.5580602629270783, 1.066092096583277, 0.4421730045157831]
      id: Object5
    - id: table_leg_left_back
      primitive_poses:
        - position: [0.2360948142801498, 1.79418202129711, -0.107826995484217]
          orientation: [0, 0, 0.4473455190345291, 0.894361217070445]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      primitive_poses:
        - position: [-0.3036927615993603, 1.074022752158594, -0.107826995484217]
          orientation: [0, 0, 0.4473455190345291, 0.894361217070445]
    - id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.4473455190345291, 0.894361217070445]
          position: [1.596395655986236, 0.7745832668580359, -0.107826995484217]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.4473455190345291, 0.894361217070445]
          position: [1.056608080106726, 0.05442399771951928, -0.107826995484217]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      primitive_poses:
        - position: [0.6463514471934382, 0.9243030095083149, 0.242173004515783]
          orientation: [0, 0, 0.4473455190345291, 0.894361217070445]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box