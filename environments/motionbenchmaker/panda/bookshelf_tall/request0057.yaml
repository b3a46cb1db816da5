planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
goal_constraints:
  - joint_constraints:
      - position: 1.237426530701489
        joint_name: panda_joint1
      - position: 0.9131665674815721
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -1.009024015816854
      - position: -1.106918204381147
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.874982227405003
      - position: 3.035755511672785
        joint_name: panda_joint6
      - position: 1.265849109760618
        joint_name: panda_joint7
group_name: panda_arm
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]