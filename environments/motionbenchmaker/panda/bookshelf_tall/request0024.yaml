goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.428361820848972
      - position: -0.9569248598877581
        joint_name: panda_joint2
      - position: -2.301143816842844
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -2.050608598781116
      - position: 2.8973
        joint_name: panda_joint5
      - position: 2.054761148709185
        joint_name: panda_joint6
      - position: 0.238345921091154
        joint_name: panda_joint7
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
planner_id: BKPIECEGood
group_name: panda_arm
max_velocity_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0