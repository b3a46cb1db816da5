max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.130225869882556
      - joint_name: panda_joint2
        position: 1.464855863754332
      - position: -1.705925251181405
        joint_name: panda_joint3
      - position: -2.078123884127913
        joint_name: panda_joint4
      - position: 2.897175582207513
        joint_name: panda_joint5
      - position: 2.570018140609882
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 2.473442152032196
num_planning_attempts: 2
allowed_planning_time: 60