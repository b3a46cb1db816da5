allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: -1.651018825728446
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.7628
      - position: 0.3399126238518295
        joint_name: panda_joint3
      - position: -0.9433204371362112
        joint_name: panda_joint4
      - position: -0.7050835154114165
        joint_name: panda_joint5
      - position: 2.620325382750512
        joint_name: panda_joint6
      - position: -0.5631125298645899
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
max_velocity_scaling_factor: 0