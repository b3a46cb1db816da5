group_name: panda_arm
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
max_velocity_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: 0.3098831080528994
        joint_name: panda_joint1
      - position: 1.314703186985973
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -1.109208494007928
      - joint_name: panda_joint4
        position: -0.9743872351763677
      - position: -2.897241645375496
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.82476466704062
      - joint_name: panda_joint7
        position: 1.60708923239976