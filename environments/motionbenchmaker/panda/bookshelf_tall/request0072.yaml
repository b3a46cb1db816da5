group_name: panda_arm
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -1.86975533030296
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.3623813042962246
      - position: 1.607550845491326
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.628998142068462
      - joint_name: panda_joint5
        position: -0.5243909251705062
      - joint_name: panda_joint6
        position: 3.259058027860417
      - position: -1.467022962234367
        joint_name: panda_joint7
num_planning_attempts: 2
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
allowed_planning_time: 60
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0