max_acceleration_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.309513321084971
      - position: 0.7631044187390424
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.1130823063528044
      - joint_name: panda_joint4
        position: -0.5686060240298959
      - position: -0.9127369286350538
        joint_name: panda_joint5
      - position: 2.714238949701982
        joint_name: panda_joint6
      - position: -1.410931135709681
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
group_name: panda_arm
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []