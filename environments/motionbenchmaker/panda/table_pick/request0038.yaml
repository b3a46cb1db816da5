allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - position: -0.2002207600764835
        joint_name: panda_joint1
      - position: 1.188503893767459
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -1.109605585671271
      - position: -0.5880069101658981
        joint_name: panda_joint4
      - position: -1.936828020538502
        joint_name: panda_joint5
      - position: 3.227480062152253
        joint_name: panda_joint6
      - position: 0.5658610651661417
        joint_name: panda_joint7
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
group_name: panda_arm