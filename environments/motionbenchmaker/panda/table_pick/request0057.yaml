group_name: panda_arm
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.284494426157713
      - position: 1.762799535307575
        joint_name: panda_joint2
      - position: -1.616292866948779
        joint_name: panda_joint3
      - position: -1.182446426742248
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.74533496161619
      - joint_name: panda_joint6
        position: 2.977996726823508
      - joint_name: panda_joint7
        position: 2.154107508271973
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]