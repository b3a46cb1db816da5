max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.280883996667042
        joint_name: panda_joint1
      - position: 1.285779941657852
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -1.012075739061427
      - joint_name: panda_joint4
        position: -2.131705582746071
      - joint_name: panda_joint5
        position: -2.311935276314282
      - position: 2.351619942189745
        joint_name: panda_joint6
      - position: 1.393139602419509
        joint_name: panda_joint7
group_name: panda_arm
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
allowed_planning_time: 60
num_planning_attempts: 2