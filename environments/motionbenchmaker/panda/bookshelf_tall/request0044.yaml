max_velocity_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 2.395117660695448
        joint_name: panda_joint1
      - position: -1.727717493711882
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -1.624672752607334
      - joint_name: panda_joint4
        position: -0.7048125241366625
      - position: 1.72439747165317
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.984759129521171
      - position: 0.5681830822967656
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood