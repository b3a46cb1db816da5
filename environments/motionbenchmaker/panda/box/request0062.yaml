max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.5386214443021839
      - position: 1.638932924084619
        joint_name: panda_joint2
      - position: -0.1597143812964048
        joint_name: panda_joint3
      - position: -1.272992250877447
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 0.6153245664838161
      - position: 2.865291507715481
        joint_name: panda_joint6
      - position: -1.112929117732417
        joint_name: panda_joint7
group_name: panda_arm
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
allowed_planning_time: 60
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2