goal_constraints:
  - joint_constraints:
      - position: -1.097382023045462
        joint_name: panda_joint1
      - position: -1.252728353118349
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.155272096868127
      - position: -1.606638603590979
        joint_name: panda_joint4
      - position: -2.496819539153096
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.49513299148906
      - joint_name: panda_joint7
        position: 1.261317003303382
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
planner_id: BKPIECEGood
allowed_planning_time: 60