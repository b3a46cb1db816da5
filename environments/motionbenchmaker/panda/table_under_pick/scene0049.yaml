world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.4944561591310661, 0.8692025694263413]
          position: [0.3839652693900102, 0.8009047269362259, 0.313804291516611]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [-0.02547307312066083, 0.8743780951968269, 0.363804291516611]
          orientation: [0, 0, 0.188261323405567, 0.9821189714640404]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, -0.1980560954782302, 0.9801906870828341]
          position: [0.6749584370609019, 1.179523564251555, 0.363804291516611]
      id: Object1
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.9017684681665912, 0.4322194232337085]
          position: [0.7019328954532232, 0.8271397166906161, 0.413804291516611]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.1195763582513512, 0.7844978535982192, 0.413804291516611]
          orientation: [0, 0, 0.9131454943441867, 0.4076337892752646]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.7823227434010903, 0.6228732817816087]
          position: [0.5321404474741178, 0.6140696258695543, 0.413804291516611]
      id: Object4
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9087197494568995, 0.4174067763549004]
          position: [0.3249688955482194, 1.127297151962057, 0.413804291516611]
    - primitive_poses:
        - position: [-0.02625793469285026, 1.849689076931867, -0.136195708483389]
          orientation: [0, 0, 0.4944561591310661, 0.8692025694263413]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
    - primitive_poses:
        - position: [-0.4861815267480871, 1.076080461758143, -0.136195708483389]
          orientation: [0, 0, 0.4944561591310661, 0.8692025694263413]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.4944561591310661, 0.8692025694263413]
          position: [1.435002782857518, 0.9809445141608648, -0.136195708483389]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.4944561591310661, 0.8692025694263413]
          position: [0.9750791908022816, 0.20733589898714, -0.136195708483389]
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - position: [0.4744106280547158, 1.028512487959504, 0.2138042915166109]
          orientation: [0, 0, 0.4944561591310661, 0.8692025694263413]
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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