allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.430633956420138
      - joint_name: panda_joint2
        position: 0.863318712077825
      - position: 0.4350040676818178
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.120674457877188
      - joint_name: panda_joint5
        position: -2.787424788642078
      - position: 2.703876084470958
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.135567570969131
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
group_name: panda_arm
num_planning_attempts: 2