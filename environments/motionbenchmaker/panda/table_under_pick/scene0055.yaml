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
      primitive_poses:
        - position: [0.08116687953256503, -0.9147240288625655, 0.3637226501468112]
          orientation: [0, 0, -0.6992756707529804, 0.7148521079866587]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [0.4278316342797, -0.8814107089414436, 0.4137226501468111]
          orientation: [0, 0, -0.5829288507112934, 0.8125232027507957]
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - position: [0.0788439473150897, -1.352595244167213, 0.4137226501468111]
          orientation: [-0, -0, -0.9394834160987423, 0.3425943824341512]
      id: Object1
    - primitive_poses:
        - position: [-0.1774931461677122, -1.214852921833371, 0.4637226501468111]
          orientation: [0, 0, -0.8240471314074808, 0.5665212486916111]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [-0, -0, -0.9356097228990994, 0.3530360412432003]
          position: [0.2966835541055817, -0.6494638527793255, 0.4637226501468111]
      id: Object3
    - primitive_poses:
        - position: [-0.1080908148766805, -0.8138036472759077, 0.4637226501468111]
          orientation: [0, 0, -0.480313039656681, 0.8770971348349963]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [-0, -0, -0.990631550478544, 0.136561821884727]
          position: [0.3690527781485258, -1.208207409227536, 0.4637226501468111]
      id: Object5
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.6992756707529804, 0.7148521079866587]
          position: [0.9497366566895579, -1.563672747062247, -0.08627734985318888]
    - id: table_leg_left_front
      primitive_poses:
        - position: [0.9299122913622127, -0.6638911099194524, -0.08627734985318888]
          orientation: [0, 0, -0.6992756707529804, 0.7148521079866587]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.6992756707529804, 0.7148521079866587]
          position: [-0.7498508801357212, -1.601118770458344, -0.08627734985318888]
    - id: table_leg_right_front
      primitive_poses:
        - position: [-0.7696752454630664, -0.701337133315549, -0.08627734985318888]
          orientation: [0, 0, -0.6992756707529804, 0.7148521079866587]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.09003070561324573, -1.132504940188898, 0.2637226501468111]
          orientation: [0, 0, -0.6992756707529804, 0.7148521079866587]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
robot_model_name: panda
name: ""
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]