start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    position: [0.3925428663480093, 1.7628, 0.8914250986628206, -1.089998920335094, 2.659998154038089, 2.193143642119618, 0.1142318477591461, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
group_name: panda_arm
allowed_planning_time: 60
planner_id: BKPIECEGood
num_planning_attempts: 2
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.173159961628608
      - position: -1.179312989308125
        joint_name: panda_joint2
      - position: 2.8973
        joint_name: panda_joint3
      - position: -0.5141483003976752
        joint_name: panda_joint4
      - position: -2.339362667238328
        joint_name: panda_joint5
      - position: 3.010150327308194
        joint_name: panda_joint6
      - position: 0.2147410115321799
        joint_name: panda_joint7