num_planning_attempts: 2
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
group_name: panda_arm
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.2630782874587533
      - joint_name: panda_joint2
        position: 1.7628
      - joint_name: panda_joint3
        position: 0.3283280031930499
      - position: -1.101914546022781
        joint_name: panda_joint4
      - position: -0.8735616025603359
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.728644680062234
      - joint_name: panda_joint7
        position: -0.4759457055627396
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood