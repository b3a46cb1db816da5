workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    position: [-2.33584412914609, -1.7628, -2.179729480235977, -1.5069049577934, 2.524930934608168, 2.107928441679856, -0.05285313380600534, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
num_planning_attempts: 2
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.6357792030090392
      - joint_name: panda_joint2
        position: -0.9038253110430334
      - joint_name: panda_joint3
        position: 2.089265480671514
      - position: -1.418228481755339
        joint_name: panda_joint4
      - position: -2.807226237109658
        joint_name: panda_joint5
      - position: 2.817173783804447
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.225277024116017