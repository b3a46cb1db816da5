max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.632161633992766
      - position: -0.6643565589943161
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -2.691879318933025
      - position: -1.447779684619247
        joint_name: panda_joint4
      - position: -2.897297232941831
        joint_name: panda_joint5
      - position: 2.602206495053571
        joint_name: panda_joint6
      - position: 0.303142329774049
        joint_name: panda_joint7
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
group_name: panda_arm
allowed_planning_time: 60