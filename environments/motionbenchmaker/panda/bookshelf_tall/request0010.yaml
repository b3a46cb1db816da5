goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.434978104259746
      - position: -1.308506766220258
        joint_name: panda_joint2
      - position: -1.710263437413322
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.051287681605044
      - joint_name: panda_joint5
        position: -2.807387411562861
      - joint_name: panda_joint6
        position: 2.55669087591513
      - joint_name: panda_joint7
        position: -0.8321258932483901
planner_id: BKPIECEGood
allowed_planning_time: 60
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]