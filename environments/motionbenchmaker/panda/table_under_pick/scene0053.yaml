world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [-0.05176519177001941, 0.9351494143689627, 0.3861983934888018]
          orientation: [0, 0, 0.6965791955981824, 0.717479912094958]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - orientation: [0, 0, 0.9551192163510496, 0.2962216780672151]
          position: [-0.5790632970348225, 0.8700898155126758, 0.4361983934888017]
      id: Cube
    - id: Object1
      primitive_poses:
        - position: [-0.1198750971541414, 1.487004984763781, 0.4361983934888017]
          orientation: [0, 0, 0.9780249530505779, 0.2084878682571595]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitive_poses:
        - position: [0.09958460607211361, 1.207283514128902, 0.4861983934888017]
          orientation: [0, 0, 0.4189807515016673, 0.9079951155546476]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [-0.2615058302317059, 0.6585344681260191, 0.4861983934888017]
          orientation: [0, 0, 0.8178459974264191, 0.5754371594653801]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.9840949033529501, 0.1776435228054981]
          position: [0.1867787787279799, 0.7917312488070006, 0.4861983934888017]
    - id: Object5
      primitive_poses:
        - position: [-0.3829447032749427, 1.208846051960076, 0.4861983934888017]
          orientation: [0, 0, 0.9297280833855606, 0.3682467799780629]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [-0.9256817103473216, 1.6269211241052, -0.06380160651119832]
          orientation: [0, 0, 0.6965791955981826, 0.717479912094958]
      id: table_leg_left_back
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.6965791955981826, 0.717479912094958]
          position: [-0.9522810740149413, 0.7273142800602704, -0.06380160651119832]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.6965791955981826, 0.717479912094958]
          position: [0.7735756617375447, 1.576677881621918, -0.06380160651119832]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6965791955981826, 0.717479912094958]
          position: [0.7469762980699249, 0.6770710375769887, -0.06380160651119832]
      id: table_leg_right_front
    - primitive_poses:
        - orientation: [0, 0, 0.6965791955981826, 0.717479912094958]
          position: [-0.08935270613869842, 1.151996080841094, 0.2861983934888017]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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