workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
group_name: panda_arm
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [2.318634846989977, -1.7628, -2.037270368943767, -1.383031579109166, 2.578126396034609, 2.251883626582158, -0.1360624982143539, 0.065, 0.065]
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.5317429603768826
      - joint_name: panda_joint2
        position: 0.7810222957613314
      - position: 0.751438917172597
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.269198413737578
      - position: -2.746063769511446
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.691791462139884
      - position: -0.08390544415580975
        joint_name: panda_joint7
num_planning_attempts: 2