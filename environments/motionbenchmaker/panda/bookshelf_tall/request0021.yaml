num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.532512461953252
      - joint_name: panda_joint2
        position: -0.7658477763775342
      - joint_name: panda_joint3
        position: 2.8973
      - joint_name: panda_joint4
        position: -0.650289796246046
      - joint_name: panda_joint5
        position: -0.07111077437239598
      - position: 2.962270741944035
        joint_name: panda_joint6
      - position: -2.107986053219898
        joint_name: panda_joint7
group_name: panda_arm
max_velocity_scaling_factor: 0