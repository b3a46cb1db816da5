num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - position: 0.8201290342413514
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.558669845573194
      - joint_name: panda_joint3
        position: 1.358266990381674
      - joint_name: panda_joint4
        position: -0.9717557776952631
      - position: 2.878379165786862
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.719024505449382
      - position: -0.3543500788087754
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
group_name: panda_arm
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
allowed_planning_time: 60