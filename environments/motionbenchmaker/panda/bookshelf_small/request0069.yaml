max_velocity_scaling_factor: 0
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
goal_constraints:
  - joint_constraints:
      - position: 0.7302515634241596
        joint_name: panda_joint1
      - position: 1.753703597035813
        joint_name: panda_joint2
      - position: -1.466113661271693
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.575010366418537
      - position: -2.831283415592422
        joint_name: panda_joint5
      - position: 2.480227006449731
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 2.192450423860254
group_name: panda_arm
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood