group_name: panda_arm
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.8601425439333958
      - position: 1.186782418984985
        joint_name: panda_joint2
      - position: -0.9379312540754612
        joint_name: panda_joint3
      - position: -0.7462650670128883
        joint_name: panda_joint4
      - position: -1.890930623811057
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.037023791020645
      - position: 0.3906119956749839
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
num_planning_attempts: 2
max_velocity_scaling_factor: 0