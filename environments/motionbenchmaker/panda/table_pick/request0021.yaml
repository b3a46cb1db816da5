max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -1.708439181393379
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.563010164297687
      - joint_name: panda_joint3
        position: 1.683152583787094
      - joint_name: panda_joint4
        position: -0.957566795548713
      - position: 0.08183991048522575
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.748646048940134
      - joint_name: panda_joint7
        position: 2.18818904058806
planner_id: BKPIECEGood
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]