group_name: panda_arm
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - position: -0.9457583942967888
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.7628
      - position: 0.4586333279958663
        joint_name: panda_joint3
      - position: -1.111850995200362
        joint_name: panda_joint4
      - position: -1.092867591492653
        joint_name: panda_joint5
      - position: 2.638416389543562
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.3185501854071309
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
num_planning_attempts: 2