planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
group_name: panda_arm
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 2.329200094111332
        joint_name: panda_joint1
      - position: -1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -2.863916965592193
      - joint_name: panda_joint4
        position: -0.8832676417352576
      - joint_name: panda_joint5
        position: -0.5220418715471468
      - joint_name: panda_joint6
        position: 2.586202146237822
      - joint_name: panda_joint7
        position: -0.4628918084781162
num_planning_attempts: 2
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]