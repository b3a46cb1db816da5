num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.259653743652814
      - position: 0.1040508939646414
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.633323103865146
      - joint_name: panda_joint4
        position: -1.260347812924846
      - joint_name: panda_joint5
        position: -2.842919825345532
      - position: 3.573626765092911
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.4611940937045722
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
planner_id: BKPIECEGood
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
group_name: panda_arm