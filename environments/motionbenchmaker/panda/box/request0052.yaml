planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
goal_constraints:
  - joint_constraints:
      - position: 1.134696298650985
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.7628
      - joint_name: panda_joint3
        position: -0.1845299202900464
      - joint_name: panda_joint4
        position: -0.9584519595623822
      - position: 0.40286366050395
        joint_name: panda_joint5
      - position: 2.691265332617836
        joint_name: panda_joint6
      - position: -0.9756489052395378
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
group_name: panda_arm
num_planning_attempts: 2