goal_constraints:
  - joint_constraints:
      - position: 1.554683185717344
        joint_name: panda_joint1
      - position: -1.659624760509971
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -1.187739069303084
      - joint_name: panda_joint4
        position: -2.021215834009303
      - joint_name: panda_joint5
        position: -2.8973
      - position: 1.937982758934564
        joint_name: panda_joint6
      - position: -1.190965697683082
        joint_name: panda_joint7
num_planning_attempts: 2
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
group_name: panda_arm