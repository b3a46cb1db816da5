planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.386526540325567
      - position: -1.286459584997895
        joint_name: panda_joint2
      - position: 2.76571123198763
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.275507114389875
      - position: 1.965901144786704
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.643484740520081
      - position: 2.30401431599845
        joint_name: panda_joint7
allowed_planning_time: 60
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
max_velocity_scaling_factor: 0