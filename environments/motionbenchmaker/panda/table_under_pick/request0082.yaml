group_name: panda_arm
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [1.948044436544758, 1.732123782072715, -1.095337494262713, -1.503708800966702, -2.187914427788044, 2.51609818462063, 1.448021410790624, 0.065, 0.065]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 1.729863287007817
        joint_name: panda_joint1
      - position: 0.7327546998572683
        joint_name: panda_joint2
      - position: -0.9984480469782008
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.46190877775334
      - position: -2.8973
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.839287950947368
      - joint_name: panda_joint7
        position: 1.149906278131799
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]