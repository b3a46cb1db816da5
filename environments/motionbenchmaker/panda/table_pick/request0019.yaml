max_acceleration_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -2.175839625839683
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.173322182287708
      - position: 1.886003773461858
        joint_name: panda_joint3
      - position: -1.07364526060957
        joint_name: panda_joint4
      - position: -2.700363458674083
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.060789157671628
      - joint_name: panda_joint7
        position: 1.414039653860263
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
num_planning_attempts: 2
group_name: panda_arm