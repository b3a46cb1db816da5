group_name: panda_arm
planner_id: BKPIECEGood
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
goal_constraints:
  - joint_constraints:
      - position: -0.7480065113979498
        joint_name: panda_joint1
      - position: 0.8225046849154473
        joint_name: panda_joint2
      - position: -0.654985911742204
        joint_name: panda_joint3
      - position: -1.159712591787603
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.897291912672851
      - position: 2.871339150695875
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.016584960649328
max_velocity_scaling_factor: 0
allowed_planning_time: 60