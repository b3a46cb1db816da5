workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
allowed_planning_time: 60
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -1.20582225614456
        joint_name: panda_joint1
      - position: 1.217276175587875
        joint_name: panda_joint2
      - position: 0.7602779717389739
        joint_name: panda_joint3
      - position: -1.34878751507426
        joint_name: panda_joint4
      - position: 2.8973
        joint_name: panda_joint5
      - position: 2.387427300612789
        joint_name: panda_joint6
      - position: 0.2440863610600336
        joint_name: panda_joint7
group_name: panda_arm