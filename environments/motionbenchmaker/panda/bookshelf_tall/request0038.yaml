num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.087923449763534
      - joint_name: panda_joint2
        position: -0.7239542625794702
      - joint_name: panda_joint3
        position: -2.8973
      - position: -1.101968929137393
        joint_name: panda_joint4
      - position: -2.783127870926615
        joint_name: panda_joint5
      - position: 2.874861064836537
        joint_name: panda_joint6
      - position: 0.2846600768604491
        joint_name: panda_joint7
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60