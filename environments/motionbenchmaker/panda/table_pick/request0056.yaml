start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.2227228001288123
      - joint_name: panda_joint2
        position: 1.366210734022552
      - position: 1.15078217576167
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.7081320307861052
      - joint_name: panda_joint5
        position: 0.2664308323259305
      - position: 3.647952111521803
        joint_name: panda_joint6
      - position: 2.572879321447684
        joint_name: panda_joint7
num_planning_attempts: 2
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]