group_name: panda_arm
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.4399101952951517
      - position: 0.9971253318505542
        joint_name: panda_joint2
      - position: -1.551380291893597
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.976908192077445
      - joint_name: panda_joint5
        position: 2.806783780385159
      - position: 2.25322510625776
        joint_name: panda_joint6
      - position: 2.051739156984766
        joint_name: panda_joint7