workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
max_velocity_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.322243108951089
      - position: 1.13505718471578
        joint_name: panda_joint2
      - position: -0.2875869964306897
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.6644689249861072
      - position: -2.897286659544104
        joint_name: panda_joint5
      - position: 2.935067050056527
        joint_name: panda_joint6
      - position: 0.8071044299700366
        joint_name: panda_joint7
planner_id: BKPIECEGood
num_planning_attempts: 2
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []