workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
allowed_planning_time: 60
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.686375401407615
      - joint_name: panda_joint2
        position: -0.813665217385198
      - joint_name: panda_joint3
        position: 2.384844140127968
      - joint_name: panda_joint4
        position: -1.274610695939633
      - joint_name: panda_joint5
        position: -2.759426690209905
      - joint_name: panda_joint6
        position: 2.82621009537578
      - joint_name: panda_joint7
        position: 0.9496288694195775
group_name: panda_arm
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0