group_name: panda_arm
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -2.640986817214145
        joint_name: panda_joint1
      - position: -1.332936542029596
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -2.049521948983859
      - position: -1.978028987906462
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.776053899869422
      - position: 2.176331762312985
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.1368526988440001
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
num_planning_attempts: 2
planner_id: BKPIECEGood