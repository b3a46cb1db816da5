start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
group_name: panda_arm
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -1.636340205908874
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.7628
      - position: 0.4848947133031062
        joint_name: panda_joint3
      - position: -1.025176176852234
        joint_name: panda_joint4
      - position: -1.010464873884073
        joint_name: panda_joint5
      - position: 2.562593753544411
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.3126744316524017
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
num_planning_attempts: 2