num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 1.752315255412531
        joint_name: panda_joint1
      - position: -1.348766252331969
        joint_name: panda_joint2
      - position: -2.705115112766869
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.8280353071584499
      - joint_name: panda_joint5
        position: -2.896963838703846
      - position: 2.480709894229591
        joint_name: panda_joint6
      - position: 0.1557935180050486
        joint_name: panda_joint7
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
group_name: panda_arm