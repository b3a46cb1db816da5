workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: panda_arm
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
goal_constraints:
  - joint_constraints:
      - position: -1.07381486686241
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.7628
      - joint_name: panda_joint3
        position: 1.146522391966041
      - position: -2.146974775059855
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.392442520495189
      - joint_name: panda_joint6
        position: 2.520318358662437
      - position: -0.3688763977114392
        joint_name: panda_joint7
num_planning_attempts: 2
allowed_planning_time: 60
max_acceleration_scaling_factor: 0