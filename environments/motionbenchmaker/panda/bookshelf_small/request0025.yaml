workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
allowed_planning_time: 60
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.2843074513951348
      - position: 0.921487953616077
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.9162973107858929
      - joint_name: panda_joint4
        position: -1.866502383856527
      - position: -2.824863915749756
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.340867996533609
      - position: 1.264205130254408
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
num_planning_attempts: 2
group_name: panda_arm
planner_id: BKPIECEGood