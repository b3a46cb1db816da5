allowed_planning_time: 60
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 2.64002408396782
        joint_name: panda_joint1
      - position: -0.7746250879349948
        joint_name: panda_joint2
      - position: -2.569570291560936
        joint_name: panda_joint3
      - position: -1.652060399150617
        joint_name: panda_joint4
      - position: -2.8973
        joint_name: panda_joint5
      - position: 2.280386597207287
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.2318613761421552
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
max_acceleration_scaling_factor: 0
group_name: panda_arm
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood