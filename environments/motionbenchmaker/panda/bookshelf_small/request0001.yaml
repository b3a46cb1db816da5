start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.48904932702624
      - joint_name: panda_joint2
        position: -0.1466710603206631
      - joint_name: panda_joint3
        position: -2.884974659739898
      - joint_name: panda_joint4
        position: -2.17455683759071
      - joint_name: panda_joint5
        position: 2.709922823933047
      - joint_name: panda_joint6
        position: 2.353209641613885
      - joint_name: panda_joint7
        position: 1.06196398075046
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0