workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.910190597983679
      - position: -1.721704809181939
        joint_name: panda_joint2
      - position: -2.888480617732204
        joint_name: panda_joint3
      - position: -0.9859023883933892
        joint_name: panda_joint4
      - position: -0.5704230380262986
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.642922789797407
      - position: -0.3958168015032503
        joint_name: panda_joint7
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
group_name: panda_arm
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood