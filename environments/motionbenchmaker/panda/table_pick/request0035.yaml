allowed_planning_time: 60
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 0.08173426011480681
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.032746644804753
      - position: 0.4682182493572574
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.171978137665306
      - position: -2.8973
        joint_name: panda_joint5
      - position: 2.481493531596668
        joint_name: panda_joint6
      - position: 0.1895374486914828
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0