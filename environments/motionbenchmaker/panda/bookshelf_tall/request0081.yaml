allowed_planning_time: 60
num_planning_attempts: 2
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
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
group_name: panda_arm
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 2.80655153946989
        joint_name: panda_joint1
      - position: -0.9593017870773756
        joint_name: panda_joint2
      - position: -2.897244468880529
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.7756510161805796
      - joint_name: panda_joint5
        position: -2.240298879583013
      - joint_name: panda_joint6
        position: 2.823621656513122
      - position: -0.302898147107902
        joint_name: panda_joint7
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0