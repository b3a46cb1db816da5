planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
max_velocity_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -1.977981942754262
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.422212773321486
      - position: 2.511424556216738
        joint_name: panda_joint3
      - position: -0.1586283127078089
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.385187541389253
      - position: 3.244318131902229
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 2.1628138681033
group_name: panda_arm
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]