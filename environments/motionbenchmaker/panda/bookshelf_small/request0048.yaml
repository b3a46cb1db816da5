goal_constraints:
  - joint_constraints:
      - position: 0.7108904581035418
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.08831830418376027
      - position: -0.01266227895764304
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.590769371666647
      - position: -1.413181998309073
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.670384358292452
      - joint_name: panda_joint7
        position: -0.9629015287382405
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
max_velocity_scaling_factor: 0
num_planning_attempts: 2
group_name: panda_arm
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""