goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.4607003271840845
      - joint_name: panda_joint2
        position: 0.9917915479226384
      - position: -0.8148207943255753
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.837226605190457
      - position: -2.462461092227869
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.081803063016465
      - joint_name: panda_joint7
        position: 0.7664139694833734
num_planning_attempts: 2
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
max_velocity_scaling_factor: 0
group_name: panda_arm