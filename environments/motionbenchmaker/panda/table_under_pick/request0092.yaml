num_planning_attempts: 2
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0.2298339752430056, 1.7628, 0.9700310950348078, -1.411337579488765, 2.596619185364159, 2.090145143429091, -0.05416841029650183, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 1.176210495551606
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.478959578149
      - joint_name: panda_joint3
        position: -0.9246216640306484
      - position: -0.1227120220929178
        joint_name: panda_joint4
      - position: 2.557678829202383
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.393937987290175
      - joint_name: panda_joint7
        position: 2.284883613918599
group_name: panda_arm
max_velocity_scaling_factor: 0