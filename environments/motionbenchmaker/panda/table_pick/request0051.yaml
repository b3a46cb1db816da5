max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
goal_constraints:
  - joint_constraints:
      - position: 0.05253773633736933
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.121355709260847
      - joint_name: panda_joint3
        position: -0.9351255543853809
      - joint_name: panda_joint4
        position: -0.8580499201001833
      - joint_name: panda_joint5
        position: -2.613925662746204
      - position: 3.013856351568773
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.075350559233619
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
planner_id: BKPIECEGood
group_name: panda_arm