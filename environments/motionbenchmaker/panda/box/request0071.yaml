start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.371343897224031
      - position: -1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.734803511066058
      - joint_name: panda_joint4
        position: -1.067424939706001
      - position: 0.9524332792067555
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.656817639060798
      - position: -1.208611454990939
        joint_name: panda_joint7
group_name: panda_arm
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
max_velocity_scaling_factor: 0