num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: panda_arm
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.2851999046734869
      - position: 1.279241898047458
        joint_name: panda_joint2
      - position: -0.3891042270709109
        joint_name: panda_joint3
      - position: -0.3157596056786428
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.8973
      - joint_name: panda_joint6
        position: 3.141957776594174
      - position: 0.914937050805108
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_velocity_scaling_factor: 0