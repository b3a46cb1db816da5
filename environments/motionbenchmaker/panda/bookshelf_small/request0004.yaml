num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.076385236734182
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.132368650673994
      - joint_name: panda_joint3
        position: -2.535354691639763
      - joint_name: panda_joint4
        position: -1.64183258598245
      - joint_name: panda_joint5
        position: 2.897299915807208
      - joint_name: panda_joint6
        position: 2.129594849110961
      - joint_name: panda_joint7
        position: 0.3579227590344753
planner_id: BKPIECEGood
group_name: panda_arm
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0