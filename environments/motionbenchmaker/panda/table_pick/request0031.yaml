workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
group_name: panda_arm
planner_id: BKPIECEGood
allowed_planning_time: 60
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.5299838732029154
      - position: 1.432820703566469
        joint_name: panda_joint2
      - position: -1.520365200007998
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.06796389123594233
      - joint_name: panda_joint5
        position: -2.007873196109763
      - joint_name: panda_joint6
        position: 3.287117886874302
      - joint_name: panda_joint7
        position: 1.162677022413227
max_acceleration_scaling_factor: 0