goal_constraints:
  - joint_constraints:
      - position: -1.725895807724774
        joint_name: panda_joint1
      - position: -1.185863007230355
        joint_name: panda_joint2
      - position: 2.744662042674516
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.111486312047904
      - joint_name: panda_joint5
        position: 2.8973
      - position: 2.368760212952358
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.338459450124217
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
group_name: panda_arm
max_velocity_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""