goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.766982180056188
      - joint_name: panda_joint2
        position: 1.253181835080349
      - joint_name: panda_joint3
        position: 2.897118976583219
      - position: -0.2516901790143701
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.494401128628144
      - position: 2.553441842783304
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -2.675890858055138
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
group_name: panda_arm
max_velocity_scaling_factor: 0