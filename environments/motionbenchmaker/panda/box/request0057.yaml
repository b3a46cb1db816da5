num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.7759353851178624
      - joint_name: panda_joint2
        position: 1.7628
      - position: 0.596998257924365
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.227373892246506
      - joint_name: panda_joint5
        position: -1.39330411726454
      - position: 2.545211651427627
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.01891801345536726
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
planner_id: BKPIECEGood
group_name: panda_arm
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""