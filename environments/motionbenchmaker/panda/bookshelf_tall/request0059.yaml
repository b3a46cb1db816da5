max_velocity_scaling_factor: 0
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
group_name: panda_arm
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - position: -0.3394507499824069
        joint_name: panda_joint1
      - position: 0.4098013417063615
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.8170802261895821
      - position: -1.264642821808471
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 0.7296264177238736
      - position: 3.112757721755278
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 2.8973