max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
group_name: panda_arm
allowed_planning_time: 60
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.1150637056761896
      - joint_name: panda_joint2
        position: 0.8204329370271791
      - position: 1.001845491544876
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.241803694312241
      - joint_name: panda_joint5
        position: 0.3677711418246657
      - position: 3.447747452269825
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 2.8973
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
num_planning_attempts: 2