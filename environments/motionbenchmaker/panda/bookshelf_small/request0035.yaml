goal_constraints:
  - joint_constraints:
      - position: -1.669386982087206
        joint_name: panda_joint1
      - position: 0.1228446924470454
        joint_name: panda_joint2
      - position: -0.08070346636393136
        joint_name: panda_joint3
      - position: -2.031601421712565
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.433811267969419
      - joint_name: panda_joint6
        position: 2.409812528814673
      - position: 1.377328781489885
        joint_name: panda_joint7
group_name: panda_arm
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
num_planning_attempts: 2
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]