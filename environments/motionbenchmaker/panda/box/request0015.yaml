start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
num_planning_attempts: 2
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
group_name: panda_arm
allowed_planning_time: 60
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -0.2464196629511197
        joint_name: panda_joint1
      - position: 1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.2093498391484064
      - position: -0.8645892449406636
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -0.4178099991064204
      - position: 2.592888343167266
        joint_name: panda_joint6
      - position: -0.6945744549229549
        joint_name: panda_joint7