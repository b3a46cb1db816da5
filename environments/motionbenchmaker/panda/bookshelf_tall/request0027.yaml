max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
num_planning_attempts: 2
group_name: panda_arm
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -1.629427825183196
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.762799951729492
      - position: 1.769697239882264
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.386834201339275
      - joint_name: panda_joint5
        position: -2.810555653013533
      - joint_name: panda_joint6
        position: 2.171553079220104
      - joint_name: panda_joint7
        position: 2.07851639734201
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0