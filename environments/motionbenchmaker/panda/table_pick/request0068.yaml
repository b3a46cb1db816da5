num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
group_name: panda_arm
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.913068809297925
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.8937803540488737
      - position: 0.7448887251873173
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.128435873310796
      - position: -2.708260150563052
        joint_name: panda_joint5
      - position: 2.689198227041656
        joint_name: panda_joint6
      - position: -0.173910881552415
        joint_name: panda_joint7