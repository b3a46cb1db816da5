max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
goal_constraints:
  - joint_constraints:
      - position: 2.125383047775248
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.696799938610358
      - position: -1.76949614368371
        joint_name: panda_joint3
      - position: -1.872045807220801
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.848866988516519
      - joint_name: panda_joint6
        position: 2.539104733537421
      - joint_name: panda_joint7
        position: 2.781272854961129
allowed_planning_time: 60
planner_id: BKPIECEGood
num_planning_attempts: 2
max_velocity_scaling_factor: 0
group_name: panda_arm