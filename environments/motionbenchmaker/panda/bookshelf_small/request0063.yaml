start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 1.85279368583011
        joint_name: panda_joint1
      - position: 0.4049710608255107
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -1.68760973661401
      - joint_name: panda_joint4
        position: -2.097913437363601
      - position: -2.483926792566042
        joint_name: panda_joint5
      - position: 2.69989723450578
        joint_name: panda_joint6
      - position: 0.5919121310919685
        joint_name: panda_joint7
max_velocity_scaling_factor: 0