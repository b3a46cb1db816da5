allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.7406808489549008
      - position: -1.747268252419187
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.749950022835727
      - position: -1.909279007941209
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 0.4894815546634263
      - position: 3.551083298168026
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -1.060136506065749
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
group_name: panda_arm
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
num_planning_attempts: 2
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
planner_id: BKPIECEGood