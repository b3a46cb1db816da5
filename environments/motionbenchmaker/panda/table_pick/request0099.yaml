num_planning_attempts: 2
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.3018670688924662
        joint_name: panda_joint1
      - position: 1.762733233783703
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.898800811874358
      - joint_name: panda_joint4
        position: -1.068235366520148
      - joint_name: panda_joint5
        position: -0.06348053657365674
      - position: 3.751432241426062
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 2.0311426853685
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
group_name: panda_arm
allowed_planning_time: 60