workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
max_velocity_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.590057970498862
      - position: 1.555314931251678
        joint_name: panda_joint2
      - position: -2.09844815046846
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -2.025924891439945
      - joint_name: panda_joint5
        position: 2.740249247715506
      - position: 1.847470232348634
        joint_name: panda_joint6
      - position: 2.844410362084545
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
group_name: panda_arm