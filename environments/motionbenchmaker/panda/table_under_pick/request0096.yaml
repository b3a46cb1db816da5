group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: -0.7675738341444536
        joint_name: panda_joint1
      - position: 1.249415653219414
        joint_name: panda_joint2
      - position: -0.6770193904814794
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.4179737236091647
      - joint_name: panda_joint5
        position: 2.544685830828133
      - joint_name: panda_joint6
        position: 3.103848302705296
      - position: 2.021772902107405
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [1.647755901403103, -1.495590297772454, -2.433521303759036, -1.217544630692629, 2.70600099837131, 2.273303382499083, 0.3219653381123165, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
num_planning_attempts: 2
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
allowed_planning_time: 60