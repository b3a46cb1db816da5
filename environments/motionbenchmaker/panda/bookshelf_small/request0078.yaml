workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.369522072497027
      - position: -1.612683973282008
        joint_name: panda_joint2
      - position: -1.632975832699018
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.37875906948914
      - position: -0.1641308511304451
        joint_name: panda_joint5
      - position: 3.609605995880965
        joint_name: panda_joint6
      - position: 2.505505123933418
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
group_name: panda_arm
num_planning_attempts: 2