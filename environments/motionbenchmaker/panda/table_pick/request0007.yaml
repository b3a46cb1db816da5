start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
max_acceleration_scaling_factor: 0
group_name: panda_arm
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - position: -2.630164865386525
        joint_name: panda_joint1
      - position: -1.538122228194436
        joint_name: panda_joint2
      - position: -2.264932348755439
        joint_name: panda_joint3
      - position: -0.1938887070021018
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.821201674146463
      - position: 2.892184245463948
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.405988534536962
allowed_planning_time: 60
planner_id: BKPIECEGood
num_planning_attempts: 2
max_velocity_scaling_factor: 0