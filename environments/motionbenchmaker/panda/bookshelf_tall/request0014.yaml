workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.1338507683524509
      - joint_name: panda_joint2
        position: 1.148568905119316
      - position: -0.9854362922596768
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -2.024777981018958
      - joint_name: panda_joint5
        position: -2.8973
      - position: 2.043970203767856
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.571660611559904
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
max_velocity_scaling_factor: 0
group_name: panda_arm
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60