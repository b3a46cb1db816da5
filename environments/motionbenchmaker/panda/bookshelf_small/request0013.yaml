allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
group_name: panda_arm
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -2.888609111277536
        joint_name: panda_joint1
      - position: -0.4940152687106942
        joint_name: panda_joint2
      - position: -2.526801561434258
        joint_name: panda_joint3
      - position: -2.350608841892172
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.596681130535435
      - position: 2.025559686219917
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.7347493596406443