start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-2.138089297722257, 1.702199099456054, 1.034293880417898, -1.333540406232165, 2.611056737246134, 2.247655863916034, -0.04710198884731652, 0.065, 0.065]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
group_name: panda_arm
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.590314139885098
      - position: -0.6676452118190392
        joint_name: panda_joint2
      - position: -2.8973
        joint_name: panda_joint3
      - position: -1.238600005249776
        joint_name: panda_joint4
      - position: -2.725284761268681
        joint_name: panda_joint5
      - position: 2.766610205603337
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.2438651575826576