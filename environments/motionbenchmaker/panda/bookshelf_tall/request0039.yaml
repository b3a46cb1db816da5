max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
group_name: panda_arm
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
goal_constraints:
  - joint_constraints:
      - position: 1.669962447436714
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.548864879145033
      - position: -0.6354662867344921
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.105287828436784
      - joint_name: panda_joint5
        position: -2.865852614950067
      - joint_name: panda_joint6
        position: 2.157673082433337
      - joint_name: panda_joint7
        position: -1.848102906941054
num_planning_attempts: 2
max_velocity_scaling_factor: 0