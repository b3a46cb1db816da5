group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: -0.3049805033092835
        joint_name: panda_joint1
      - position: 0.3355878124537285
        joint_name: panda_joint2
      - position: 0.2075921536092489
        joint_name: panda_joint3
      - position: -1.401391156297876
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.8973
      - position: 2.969193304710444
        joint_name: panda_joint6
      - position: 0.486724011972068
        joint_name: panda_joint7
allowed_planning_time: 60
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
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
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
max_acceleration_scaling_factor: 0
num_planning_attempts: 2