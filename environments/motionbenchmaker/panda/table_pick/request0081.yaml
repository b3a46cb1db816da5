max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
group_name: panda_arm
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.626281703728112
      - joint_name: panda_joint2
        position: -1.649981724483362
      - joint_name: panda_joint3
        position: 1.49499799583331
      - position: -0.6278387417605226
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.845080197261111
      - joint_name: panda_joint6
        position: 3.194899157078849
      - joint_name: panda_joint7
        position: 2.763864690107544
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
num_planning_attempts: 2
allowed_planning_time: 60