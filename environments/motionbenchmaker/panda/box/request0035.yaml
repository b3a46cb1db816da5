max_velocity_scaling_factor: 0
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.0841112115387303
      - position: 1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.4452952135235511
      - joint_name: panda_joint4
        position: -0.977027255133197
      - position: 0.907341825912602
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.569759013465877
      - joint_name: panda_joint7
        position: -1.020266345811466
allowed_planning_time: 60
group_name: panda_arm
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0