name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
world:
  collision_objects:
    - primitive_poses:
        - position: [0.9468369563882936, -0.02375337244920232, 0.2035020744978905]
          orientation: [0, 0, -0.05589668498330176, 0.9984365581286962]
      id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [0.8491876620119585, 0.3981435446808003, 0.2535020744978904]
          orientation: [0, 0, -0.5635470882367215, 0.8260839420663695]
      id: Cube
    - primitive_poses:
        - orientation: [0, 0, 0.4068869075945421, 0.9134785407595246]
          position: [1.482849583943686, -0.1597240011410919, 0.2535020744978904]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - orientation: [0, 0, -0.7268641777863954, 0.6867812366765035]
          position: [1.156214207597524, -0.2822953667174142, 0.3035020744978905]
      id: Object2
    - id: Object3
      primitive_poses:
        - orientation: [0, 0, -0.4344401945231063, 0.9007006813490959]
          position: [0.7148073113521497, 0.2666487798476687, 0.3035020744978905]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.1325759663757775, 0.9911728472569902]
          position: [0.6988440128500125, -0.2829681195077023, 0.3035020744978905]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.3993525190649856, 0.9167974506489699]
          position: [1.211827646958569, 0.07009068113732841, 0.3035020744978905]
      id: Object5
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
      primitive_poses:
        - position: [1.651905851097195, 0.7413070657160038, -0.2464979255021096]
          orientation: [0, 0, -0.05589668498330176, 0.9984365581286962]
    - primitive_poses:
        - position: [0.7575298420030152, 0.841763794493961, -0.2464979255021096]
          orientation: [0, 0, -0.05589668498330176, 0.9984365581286962]
      id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, -0.05589668498330176, 0.9984365581286962]
          position: [1.462154252294387, -0.9480698403507797, -0.2464979255021096]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.05589668498330176, 0.9984365581286962]
          position: [0.5677782432002071, -0.8476131115728225, -0.2464979255021096]
      id: table_leg_right_front
    - primitive_poses:
        - orientation: [0, 0, -0.05589668498330176, 0.9984365581286962]
          position: [1.109842047148701, -0.05315302292840937, 0.1035020744978904]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]