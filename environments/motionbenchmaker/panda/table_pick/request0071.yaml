workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
group_name: panda_arm
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.050006723603682
      - position: -1.001384305196402
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.8973
      - position: -1.120151415792841
        joint_name: panda_joint4
      - position: -2.868798087577261
        joint_name: panda_joint5
      - position: 2.613798627234758
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.7573927522296273
max_velocity_scaling_factor: 0