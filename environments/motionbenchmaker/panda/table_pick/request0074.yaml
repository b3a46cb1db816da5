num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
group_name: panda_arm
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.116757419497899
      - joint_name: panda_joint2
        position: -1.18984543599886
      - position: 1.885115045457673
        joint_name: panda_joint3
      - position: -1.315498050548937
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.711452172261273
      - joint_name: panda_joint6
        position: 2.903454674673645
      - joint_name: panda_joint7
        position: 1.460455853652438
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
allowed_planning_time: 60