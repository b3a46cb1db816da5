num_planning_attempts: 2
planner_id: BKPIECEGood
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
goal_constraints:
  - joint_constraints:
      - position: 1.504018344794691
        joint_name: panda_joint1
      - position: -0.4837199821005629
        joint_name: panda_joint2
      - position: -2.897299767095864
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.104434064849714
      - position: -2.293184344775179
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.13996500057723
      - position: -0.1656433989888716
        joint_name: panda_joint7
group_name: panda_arm
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]