max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
allowed_planning_time: 60
num_planning_attempts: 2
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: 0.05593272713907885
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.5917744349608209
      - joint_name: panda_joint3
        position: 0.3954509864819957
      - joint_name: panda_joint4
        position: -0.940359102775323
      - joint_name: panda_joint5
        position: -2.8973
      - joint_name: panda_joint6
        position: 3.221036349958337
      - joint_name: panda_joint7
        position: 0.3216743748245678
group_name: panda_arm