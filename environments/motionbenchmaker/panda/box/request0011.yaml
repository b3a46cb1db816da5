max_acceleration_scaling_factor: 0
group_name: panda_arm
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
goal_constraints:
  - joint_constraints:
      - position: -1.484958556688611
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.7628
      - position: 2.644976149416092
        joint_name: panda_joint3
      - position: -1.261664058040262
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 1.410507445370638
      - joint_name: panda_joint6
        position: 2.641138761574105
      - joint_name: panda_joint7
        position: -1.591276899492126