num_planning_attempts: 2
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 2.896111785858318
        joint_name: panda_joint1
      - position: -0.3279416265165758
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.763893312884103
      - joint_name: panda_joint4
        position: -1.731729409676229
      - position: -2.599229335936191
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.634913887121952
      - joint_name: panda_joint7
        position: 0.4203218014814731