group_name: panda_arm
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.980210996333467
        joint_name: panda_joint1
      - position: -1.71424527238048
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -1.308639284439816
      - position: -1.456229414888002
        joint_name: panda_joint4
      - position: -2.895485614021886
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.625136253830474
      - joint_name: panda_joint7
        position: -1.272724589664762
num_planning_attempts: 2
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]