workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
num_planning_attempts: 2
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
max_acceleration_scaling_factor: 0
group_name: panda_arm
max_velocity_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.62380170033595
      - joint_name: panda_joint2
        position: 1.168994012305615
      - position: 2.048135930140235
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.626613289193259
      - position: -2.255716980066605
        joint_name: panda_joint5
      - position: 2.313888756912293
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -1.355842785254415