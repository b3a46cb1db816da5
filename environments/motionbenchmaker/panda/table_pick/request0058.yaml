workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.2793622338515168
      - position: 0.9364769616136837
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.1830157805671158
      - position: -1.213380442428454
        joint_name: panda_joint4
      - position: -2.897299782839803
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.576400746505349
      - joint_name: panda_joint7
        position: 0.7281649246262032
group_name: panda_arm
planner_id: BKPIECEGood
num_planning_attempts: 2
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0