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
robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.3944933186354075, -0.8246789328773458, 0.3005005988834381]
          orientation: [0, 0, -0.5474442647919878, 0.8368421457756294]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [0.7703887114543593, -0.5610182506215977, 0.350500598883438]
          orientation: [0, 0, -0.786825484929831, 0.6171755473647157]
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
      primitive_poses:
        - orientation: [-0, -0, -0.9180183541003057, 0.3965378941979765]
          position: [0.6121362799649019, -1.169597103526738, 0.350500598883438]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      primitive_poses:
        - orientation: [0, 0, -0.07494289645098971, 0.9971878269772131]
          position: [0.2740795403527483, -1.139222912804148, 0.4005005988834381]
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [0.6248148354890943, -0.4871864734125354, 0.4005005988834381]
          orientation: [0, 0, 0.06359111688990074, 0.9979760367126532]
      id: Object3
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.08260648080572695, 0.9965822441368766]
          position: [0.09840599975197295, -0.6287847682730361, 0.4005005988834381]
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, -0.3014773650208786, 0.9534733338589328]
          position: [0.6234379232292381, -0.9154954688124695, 0.4005005988834381]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - position: [1.462051729147768, -1.020055798234228, -0.149499401116562]
          orientation: [0, 0, -0.5474442647919879, 0.8368421457756294]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.10150313064432, -0.1954318184002671, -0.149499401116562]
          orientation: [0, 0, -0.5474442647919879, 0.8368421457756294]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
      primitive_poses:
        - position: [-0.09557134387193478, -1.701092039851851, -0.149499401116562]
          orientation: [0, 0, -0.5474442647919879, 0.8368421457756294]
    - id: table_leg_right_front
      primitive_poses:
        - position: [-0.4561199423753824, -0.8764680600178903, -0.149499401116562]
          orientation: [0, 0, -0.5474442647919879, 0.8368421457756294]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.5474442647919879, 0.8368421457756294]
          position: [0.5029658933861928, -0.9482619291260591, 0.200500598883438]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box