max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_velocity_scaling_factor: 0
group_name: panda_arm
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -0.3591973938133
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.26348877137528
      - joint_name: panda_joint3
        position: -0.4453662198726223
      - joint_name: panda_joint4
        position: -0.4603471402656558
      - position: -2.875410860743025
        joint_name: panda_joint5
      - position: 3.02768295067807
        joint_name: panda_joint6
      - position: 0.9466390266988297
        joint_name: panda_joint7
num_planning_attempts: 2
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""