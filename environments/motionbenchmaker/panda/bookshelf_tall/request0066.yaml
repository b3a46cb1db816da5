start_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.352338748365127
      - joint_name: panda_joint2
        position: -1.740149949743951
      - joint_name: panda_joint3
        position: -1.199237680144111
      - joint_name: panda_joint4
        position: -0.9285838134087664
      - position: -2.523006477238988
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.929172294550735
      - joint_name: panda_joint7
        position: -1.774208418881968
allowed_planning_time: 60
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
group_name: panda_arm
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0