num_planning_attempts: 2
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -1.257921679878317
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.643956948489073
      - position: -0.02181715327965306
        joint_name: panda_joint3
      - position: -1.086472960870493
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 0.07326487597426212
      - joint_name: panda_joint6
        position: 2.73476037905333
      - joint_name: panda_joint7
        position: -0.7856434468024672
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
group_name: panda_arm
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""