workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - position: -0.2863966761869622
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.69127854721428
      - position: -0.06535325495168039
        joint_name: panda_joint3
      - position: -1.245587817033424
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 0.26670958860727
      - position: 2.930755380166572
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -1.009780920756342
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
group_name: panda_arm