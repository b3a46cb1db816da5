start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
group_name: panda_arm
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 2.573394427386212
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.071928348425571
      - joint_name: panda_joint3
        position: -2.89201169854124
      - joint_name: panda_joint4
        position: -0.7835341838268828
      - position: -2.715411032483519
        joint_name: panda_joint5
      - position: 2.812265963312137
        joint_name: panda_joint6
      - position: 0.1591307164007504
        joint_name: panda_joint7