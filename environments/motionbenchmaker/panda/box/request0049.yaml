start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.8973
      - position: -1.740493514643292
        joint_name: panda_joint2
      - position: 2.835726801990872
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.9794201469168567
      - position: 0.6349318561746055
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.641152498265849
      - joint_name: panda_joint7
        position: -1.126959674778539
group_name: panda_arm