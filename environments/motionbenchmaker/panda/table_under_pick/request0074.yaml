group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.792858493871991
      - joint_name: panda_joint2
        position: -0.6074371180726468
      - position: 2.8973
        joint_name: panda_joint3
      - position: -1.332536864816372
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.810802608717811
      - joint_name: panda_joint6
        position: 2.785471223862222
      - joint_name: panda_joint7
        position: 0.6135886606208701
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [1.80078894031204, -1.7628, -2.069594745452414, -1.38076099016273, 2.565605770126419, 2.233778668447695, -0.1035983800379114, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
planner_id: BKPIECEGood
num_planning_attempts: 2