workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
goal_constraints:
  - joint_constraints:
      - position: 1.024342035328261
        joint_name: panda_joint1
      - position: 0.9475323884480376
        joint_name: panda_joint2
      - position: -1.249928455667301
        joint_name: panda_joint3
      - position: -2.013948003067497
        joint_name: panda_joint4
      - position: -2.502165371234022
        joint_name: panda_joint5
      - position: 2.602665208861291
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.157878345205444
max_acceleration_scaling_factor: 0