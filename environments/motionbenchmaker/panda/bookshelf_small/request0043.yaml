start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
group_name: panda_arm
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -0.6884280752608928
        joint_name: panda_joint1
      - position: 0.8637410970310255
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.491452320429916
      - position: -2.025640392730832
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.897296519366413
      - position: 2.383036472381093
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.2633385897638587
max_velocity_scaling_factor: 0