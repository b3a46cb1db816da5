max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
num_planning_attempts: 2
planner_id: BKPIECEGood
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.562066640580185
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.2710041436389136
      - joint_name: panda_joint3
        position: -2.434516675970892
      - position: -1.51340693589002
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.386885477579193
      - joint_name: panda_joint6
        position: 2.890181670198881
      - position: -0.1331927679013722
        joint_name: panda_joint7
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: panda_arm