goal_constraints:
  - joint_constraints:
      - position: 1.077708054644262
        joint_name: panda_joint1
      - position: -1.114117744520642
        joint_name: panda_joint2
      - position: -2.329066532149582
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.638631675244812
      - position: 2.70411438022678
        joint_name: panda_joint5
      - position: 2.350293181910648
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.3585809503190339
allowed_planning_time: 60
planner_id: BKPIECEGood
num_planning_attempts: 2
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]