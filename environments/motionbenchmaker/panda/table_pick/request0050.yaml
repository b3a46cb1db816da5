group_name: panda_arm
max_velocity_scaling_factor: 0
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: 0.927909667591327
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.71941649218452
      - position: -1.886815961996415
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.12797039863309
      - joint_name: panda_joint5
        position: -0.05523769733833945
      - position: 3.72602559208093
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.3907172107835243
allowed_planning_time: 60
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
max_acceleration_scaling_factor: 0