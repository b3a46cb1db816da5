robot_model_name: panda
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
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
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1261420982140286, -1.13967931771919, 0.6799999999999999]
          orientation: [0, 0, -0.6004404360162945, 0.7996694834721167]
    - primitive_poses:
        - orientation: [0, 0, -0.6004404360162945, 0.7996694834721167]
          position: [0.6896831383418272, -0.7677198391895119, 0.6799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
    - primitive_poses:
        - orientation: [0, 0, -0.6004404360162945, 0.7996694834721167]
          position: [0.5220805052955628, -0.6081371578155134, 0.6799999999999999]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, -0.6004404360162945, 0.7996694834721167]
          position: [0.2535072822838214, -1.102683292376512, 0.08000000000000007]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3544321936825844, -0.8651008663152099, 0.08000000000000007]
          orientation: [0, 0, -0.6004404360162945, 0.7996694834721167]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.6004404360162945, 0.7996694834721167]
          position: [0.6427104126987817, -0.5730975420526307, 0.08000000000000007]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5354595603638401, -1.020784037870994, 0.3800000000000001]
          orientation: [0, 0, -0.6004404360162945, 0.7996694834721167]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.6004404360162945, 0.7996694834721167]
          position: [-0.07725954176064037, -0.9904952470584628, 0.3800000000000001]
    - primitive_poses:
        - position: [0.04804498867277343, -0.7458312232258536, 0.3800000000000001]
          orientation: [0, 0, -0.6004404360162945, 0.7996694834721167]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.3883093463853266, -1.167660341672301, 0]
          orientation: [0, 0, -0.6004404360162946, 0.7996694834721167]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.3883093463853266, -1.167660341672301, 0.3]
          orientation: [0, 0, -0.6004404360162946, 0.7996694834721167]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.3883093463853266, -1.167660341672301, 0.6000000000000001]
          orientation: [0, 0, -0.6004404360162946, 0.7996694834721167]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.3883093463853266, -1.167660341672301, 0.9000000000000001]
          orientation: [0, 0, -0.6004404360162946, 0.7996694834721167]
      id: shelf_top
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [-0.09184454693959626, -1.307131624468863, 0.12]
          orientation: [0, 0, -0.6004404360162946, 0.7996694834721167]
    - primitive_poses:
        - position: [0.8684632397102494, -1.028189058875739, 0.12]
          orientation: [0, 0, -0.6004404360162946, 0.7996694834721167]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]