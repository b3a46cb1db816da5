workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
planner_id: BKPIECEGood
num_planning_attempts: 2
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: -0.536051616070237
        joint_name: panda_joint1
      - position: 0.5261957144103457
        joint_name: panda_joint2
      - position: -0.05881538325095294
        joint_name: panda_joint3
      - position: -1.055197068499854
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 1.065504009765778
      - position: 3.162794621384327
        joint_name: panda_joint6
      - position: 2.8973
        joint_name: panda_joint7