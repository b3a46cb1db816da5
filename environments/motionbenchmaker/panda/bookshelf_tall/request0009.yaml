planner_id: BKPIECEGood
group_name: panda_arm
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -2.877037563498725
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.416609723815629
      - joint_name: panda_joint3
        position: -2.022256566028894
      - joint_name: panda_joint4
        position: -2.006131804585916
      - position: 2.892557797998379
        joint_name: panda_joint5
      - position: 1.920783270861532
        joint_name: panda_joint6
      - position: -0.2806183143681141
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
num_planning_attempts: 2
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
max_acceleration_scaling_factor: 0