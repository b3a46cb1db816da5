num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 0.6190181518180743
        joint_name: panda_joint1
      - position: 1.04921062739066
        joint_name: panda_joint2
      - position: -1.084769842010964
        joint_name: panda_joint3
      - position: -1.172637819303143
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.722592818317973
      - joint_name: panda_joint6
        position: 2.937988185718367
      - position: 1.253050623241799
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0.4994994275699947, 1.633921489147897, -0.7854242990811235, -1.133563334170616, -2.293568760759784, 2.368900315035691, 1.078681484568165, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]