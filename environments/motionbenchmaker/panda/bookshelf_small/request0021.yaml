workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.123913155388002
      - position: -0.7763254595645556
        joint_name: panda_joint2
      - position: 2.557307647865093
        joint_name: panda_joint3
      - position: -2.307498187624956
        joint_name: panda_joint4
      - position: -2.8973
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 1.810166518072352
      - position: 1.13818823165747
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
group_name: panda_arm