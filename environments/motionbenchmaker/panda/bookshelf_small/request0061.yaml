planner_id: BKPIECEGood
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
group_name: panda_arm
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.02537295410563
      - position: -0.8748275768382401
        joint_name: panda_joint2
      - position: 2.645198773768519
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.965182026907139
      - joint_name: panda_joint5
        position: -2.794080655095372
      - position: 2.034135154629361
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.013502234341625