group_name: panda_arm
allowed_planning_time: 60
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.1621239753379402
        joint_name: panda_joint1
      - position: 1.08497445583282
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -1.402315257087138
      - position: -1.187632588728833
        joint_name: panda_joint4
      - position: 2.43111377156702
        joint_name: panda_joint5
      - position: 2.943388964703656
        joint_name: panda_joint6
      - position: 2.555994191092585
        joint_name: panda_joint7
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
max_velocity_scaling_factor: 0
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]