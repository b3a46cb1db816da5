workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
goal_constraints:
  - joint_constraints:
      - position: 0.9987137610294305
        joint_name: panda_joint1
      - position: 1.7628
        joint_name: panda_joint2
      - position: 0.1107638748984727
        joint_name: panda_joint3
      - position: -1.103880022475733
        joint_name: panda_joint4
      - position: -0.3809541693789531
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.843385772798973
      - joint_name: panda_joint7
        position: -0.3395987908144282
allowed_planning_time: 60
num_planning_attempts: 2
planner_id: BKPIECEGood
group_name: panda_arm
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0