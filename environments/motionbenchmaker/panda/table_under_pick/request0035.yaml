goal_constraints:
  - joint_constraints:
      - position: 1.420634949745955
        joint_name: panda_joint1
      - position: 1.084249064253973
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.8282000025977877
      - joint_name: panda_joint4
        position: -1.014045819463121
      - joint_name: panda_joint5
        position: -2.691524911314713
      - joint_name: panda_joint6
        position: 2.86630550324819
      - position: 1.068640354992576
        joint_name: panda_joint7
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
group_name: panda_arm
planner_id: BKPIECEGood
num_planning_attempts: 2
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [1.301009083981923, 1.7628, -0.5563381316484006, -0.7637622281213727, -2.369149584122475, 2.341960332397542, 0.8283968653714145, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
max_velocity_scaling_factor: 0
allowed_planning_time: 60