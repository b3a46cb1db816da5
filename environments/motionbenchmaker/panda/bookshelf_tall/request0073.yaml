start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -2.529892587024456
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.370192478156226
      - joint_name: panda_joint3
        position: 1.547490372428399
      - position: -1.279297949297633
        joint_name: panda_joint4
      - position: -2.824409055480865
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.819998621290149
      - joint_name: panda_joint7
        position: -0.9014216895560019
group_name: panda_arm
allowed_planning_time: 60
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]