planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [0.5300253932612335, 1.7628, 0.9638766954908691, -1.145571783605943, 2.653789507840168, 2.196265330374732, 0.03229365843364988, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
num_planning_attempts: 2
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: -1.52544922716331
        joint_name: panda_joint1
      - position: -0.8450966285900072
        joint_name: panda_joint2
      - position: 2.398595387708747
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.223087413697779
      - joint_name: panda_joint5
        position: -2.811556233059559
      - position: 2.83715185156255
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.004778767787028