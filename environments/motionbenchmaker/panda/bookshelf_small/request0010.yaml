max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - position: 2.461116250326828
        joint_name: panda_joint1
      - position: -0.09143039837763851
        joint_name: panda_joint2
      - position: -2.84149524319381
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.383734095875176
      - joint_name: panda_joint5
        position: 1.237340054297595
      - position: 2.845033731119049
        joint_name: panda_joint6
      - position: 2.683818712236039
        joint_name: panda_joint7
planner_id: BKPIECEGood
num_planning_attempts: 2
group_name: panda_arm
allowed_planning_time: 60