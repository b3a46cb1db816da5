goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.226878585154046
      - position: 0.6278833310237345
        joint_name: panda_joint2
      - position: 0.1081291805744856
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.8719478740329238
      - position: -1.937207277576802
        joint_name: panda_joint5
      - position: 3.364286443630636
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.4767380734508924
num_planning_attempts: 2
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: panda_arm
allowed_planning_time: 60