allowed_planning_time: 60
max_velocity_scaling_factor: 0
num_planning_attempts: 2
group_name: panda_arm
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.293598874920687
        joint_name: panda_joint1
      - position: 1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.2834708208303821
      - position: -1.050315626416594
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 0.7418522540399203
      - position: 2.717536129341945
        joint_name: panda_joint6
      - position: -1.173408333393702
        joint_name: panda_joint7
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]