workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
num_planning_attempts: 2
group_name: panda_arm
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.138075658244722
      - joint_name: panda_joint2
        position: -0.8071152008017815
      - position: -1.566306888899652
        joint_name: panda_joint3
      - position: -1.97142500391515
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.570585531303768
      - position: 2.105331493158358
        joint_name: panda_joint6
      - position: -0.4777229579495678
        joint_name: panda_joint7