max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.3140482217429325
      - position: 0.6287886221593306
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.2488815933598395
      - joint_name: panda_joint4
        position: -0.8805504333774774
      - position: 0.4833063703857423
        joint_name: panda_joint5
      - position: 3.055271399214001
        joint_name: panda_joint6
      - position: -2.691970280783984
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
allowed_planning_time: 60
num_planning_attempts: 2
planner_id: BKPIECEGood