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
robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.2487871701389053, 0.96855817789861]
          position: [0.6995034702604108, 0.6039449275075559, 0.3477224868655799]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.3883306429306322, 0.9215201092548561]
          position: [0.3995522271339009, 0.8806149603211524, 0.3977224868655799]
      id: Cube
    - primitive_poses:
        - position: [1.2563885130009, 0.7968379341980738, 0.3977224868655799]
          orientation: [0, 0, -0.0280880854878425, 0.9996054518927093]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
    - primitive_poses:
        - position: [1.019334771373966, 0.4858952400342917, 0.4477224868655799]
          orientation: [0, 0, -0.3114751717639532, 0.9502542909003967]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - primitive_poses:
        - position: [0.4018913939090892, 0.6847016228039141, 0.4477224868655799]
          orientation: [0, 0, 0.6745735950351018, 0.7382076028336598]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.5406839471412112, 0.8412258135030094]
          position: [0.6295511998094259, 0.27088808474262, 0.4477224868655799]
      id: Object4
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.4331858001412754, 0.9013046446989846]
          position: [0.7981230690830969, 0.7849737166898617, 0.4477224868655799]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, 0.2487871701389053, 0.96855817789861]
          position: [0.8557186562680035, 1.654534659292033, -0.1022775131344202]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.06712975711430776, 1.220797932542312, -0.1022775131344202]
          orientation: [0, 0, 0.2487871701389053, 0.96855817789861]
      id: table_leg_left_front
    - primitive_poses:
        - orientation: [0, 0, 0.2487871701389053, 0.96855817789861]
          position: [1.674999140128588, 0.1649778497794968, -0.1022775131344202]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.8864102409748922, -0.2687588769702245, -0.1022775131344202]
          orientation: [0, 0, 0.2487871701389053, 0.96855817789861]
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2487871701389053, 0.96855817789861]
          position: [0.8710644486214481, 0.6928878911609043, 0.2477224868655798]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
name: ""