planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
group_name: panda_arm
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.418434223230649
      - joint_name: panda_joint2
        position: -0.878776162343082
      - joint_name: panda_joint3
        position: -1.962207332747604
      - joint_name: panda_joint4
        position: -1.527536476737498
      - joint_name: panda_joint5
        position: -2.6001835463652
      - joint_name: panda_joint6
        position: 2.193258801292986
      - position: -0.4525207469121423
        joint_name: panda_joint7
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60
num_planning_attempts: 2