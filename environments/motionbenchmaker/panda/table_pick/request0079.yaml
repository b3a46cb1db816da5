workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.178474332000632
      - joint_name: panda_joint2
        position: 1.722956304316041
      - joint_name: panda_joint3
        position: -1.736634640076811
      - joint_name: panda_joint4
        position: -0.5989147929781597
      - position: -2.639375777232019
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.015418298226347
      - position: 2.075593213410106
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
planner_id: BKPIECEGood
num_planning_attempts: 2
allowed_planning_time: 60