start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.8973
      - joint_name: panda_joint2
        position: -0.8919744074804986
      - position: -2.879256465551209
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.825008488398068
      - joint_name: panda_joint5
        position: 2.620730434966975
      - position: 2.059906599829942
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.8246248462353305
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
group_name: panda_arm
allowed_planning_time: 60