group_name: panda_arm
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [1.285399835384929, 1.7628, -1.09255122430497, -1.066500257314878, -2.279837440700703, 2.533229140068047, 1.3419168806588, 0.065, 0.065]
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 0.7564497163816749
        joint_name: panda_joint1
      - position: 0.8772949231739843
        joint_name: panda_joint2
      - position: -0.2693835750471142
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.8805480112047389
      - joint_name: panda_joint5
        position: -2.897058355289745
      - joint_name: panda_joint6
        position: 2.975570918259571
      - position: 0.7509820098961766
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
num_planning_attempts: 2