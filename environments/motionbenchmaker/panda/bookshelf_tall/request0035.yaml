num_planning_attempts: 2
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.396797814844217
      - joint_name: panda_joint2
        position: -0.7050498591951035
      - position: -2.897299999778197
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.164185343393987
      - position: 2.202867729963
        joint_name: panda_joint5
      - position: 2.764586665824949
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.517859949640269
group_name: panda_arm
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_velocity_scaling_factor: 0