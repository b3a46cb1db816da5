max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 2.490423004985458
        joint_name: panda_joint1
      - position: -1.205028759573211
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.631269548543438
      - joint_name: panda_joint4
        position: -0.263441522343952
      - joint_name: panda_joint5
        position: -2.8973
      - joint_name: panda_joint6
        position: 3.277067671912654
      - joint_name: panda_joint7
        position: 1.021008631506855
group_name: panda_arm
allowed_planning_time: 60