group_name: panda_arm
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.063746911893891
      - joint_name: panda_joint2
        position: 0.9284175400547343
      - joint_name: panda_joint3
        position: -1.252973597191611
      - joint_name: panda_joint4
        position: -1.953522026765814
      - joint_name: panda_joint5
        position: 0.2782089160580319
      - position: 3.750967168424514
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -1.698466481420106
allowed_planning_time: 60
max_velocity_scaling_factor: 0
num_planning_attempts: 2
max_acceleration_scaling_factor: 0