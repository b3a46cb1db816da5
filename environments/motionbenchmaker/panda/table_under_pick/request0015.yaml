planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
num_planning_attempts: 2
group_name: panda_arm
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - position: -1.042792034428806
        joint_name: panda_joint1
      - position: -0.8469885071633224
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.442084605341746
      - joint_name: panda_joint4
        position: -1.043694899883289
      - joint_name: panda_joint5
        position: -2.893635803634655
      - position: 2.971510624976963
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.044981358244246
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-0.5763354883584613, -1.563919959361704, 2.190597975895862, -1.625462142827008, -2.419865378192959, 2.301479443801155, 1.46296578356447, 0.065, 0.065]