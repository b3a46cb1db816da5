allowed_planning_time: 60
num_planning_attempts: 2
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
group_name: panda_arm
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.4547834183338377
      - joint_name: panda_joint2
        position: 1.56234886693186
      - position: 0.06088854928640539
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.392028916627241
      - position: -0.3240275178639753
        joint_name: panda_joint5
      - position: 2.950690315812069
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.4047388129736121