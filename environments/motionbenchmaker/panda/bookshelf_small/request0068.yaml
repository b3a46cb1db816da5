max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.8169644352960749
      - joint_name: panda_joint2
        position: 1.277586330327597
      - joint_name: panda_joint3
        position: -0.8257855914414225
      - joint_name: panda_joint4
        position: -1.591588004161818
      - joint_name: panda_joint5
        position: -2.8973
      - joint_name: panda_joint6
        position: 2.157296687783612
      - joint_name: panda_joint7
        position: 1.453685141903697
num_planning_attempts: 2
group_name: panda_arm
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
allowed_planning_time: 60
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood