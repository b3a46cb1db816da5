group_name: panda_arm
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.1409530081403515
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.599756981276574
      - joint_name: panda_joint3
        position: -0.8269319918785101
      - joint_name: panda_joint4
        position: -1.939078199092354
      - position: -2.044612224993743
        joint_name: panda_joint5
      - position: 2.363349198729066
        joint_name: panda_joint6
      - position: 0.4009600595243762
        joint_name: panda_joint7
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
num_planning_attempts: 2
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""