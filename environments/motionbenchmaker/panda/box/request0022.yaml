allowed_planning_time: 60
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.196369160676695
      - position: 1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.1155470271530407
      - joint_name: panda_joint4
        position: -1.037251412711483
      - joint_name: panda_joint5
        position: -0.3376540880506147
      - position: 2.793256997412163
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.8381795206427709
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
group_name: panda_arm