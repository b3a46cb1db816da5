num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 2.712652991654025
        joint_name: panda_joint1
      - position: -1.024694433987292
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -2.229083011838941
      - position: -0.9771519100184815
        joint_name: panda_joint4
      - position: 2.897298232281145
        joint_name: panda_joint5
      - position: 2.982426954694041
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.2924636516685071
max_acceleration_scaling_factor: 0
group_name: panda_arm
max_velocity_scaling_factor: 0