allowed_planning_time: 60
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.2497382808789885
      - joint_name: panda_joint2
        position: 1.738471773612207
      - position: -0.4906089854815857
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.121849747151374
      - joint_name: panda_joint5
        position: 1.123117219243853
      - position: 2.607037541101134
        joint_name: panda_joint6
      - position: -1.359561822126575
        joint_name: panda_joint7
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
num_planning_attempts: 2
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
group_name: panda_arm