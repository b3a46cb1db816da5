planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.4613852590242844
      - joint_name: panda_joint2
        position: -1.41683714695842
      - position: -1.782489652768595
        joint_name: panda_joint3
      - position: -2.061439075893632
        joint_name: panda_joint4
      - position: 2.8973
        joint_name: panda_joint5
      - position: 2.360970526405266
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.4117426591419891
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
allowed_planning_time: 60