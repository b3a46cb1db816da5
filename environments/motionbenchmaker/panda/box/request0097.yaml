num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.645218171689746
      - position: -1.738905856642007
        joint_name: panda_joint2
      - position: 2.851438750852288
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.100217565668123
      - position: 0.7819790146523358
        joint_name: panda_joint5
      - position: 2.733045799592094
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -1.240333696876202
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood