workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
num_planning_attempts: 2
group_name: panda_arm
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -1.835425575297793
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.154129884430234
      - position: 2.003221773527906
        joint_name: panda_joint3
      - position: -1.212247978519751
        joint_name: panda_joint4
      - position: -2.598769100118083
        joint_name: panda_joint5
      - position: 2.89544011340791
        joint_name: panda_joint6
      - position: 1.250155081838516
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
allowed_planning_time: 60