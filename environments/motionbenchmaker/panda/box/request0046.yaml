workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.2914627914859784
      - position: 1.72975321969948
        joint_name: panda_joint2
      - position: 0.03016754462206329
        joint_name: panda_joint3
      - position: -1.051071170459889
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -0.1064609437046186
      - position: 2.78157291252249
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.556500617480855
group_name: panda_arm
planner_id: BKPIECEGood
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
allowed_planning_time: 60