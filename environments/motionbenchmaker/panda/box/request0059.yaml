max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.471039782367222
        joint_name: panda_joint1
      - position: 1.7628
        joint_name: panda_joint2
      - position: -0.2557802037414111
        joint_name: panda_joint3
      - position: -1.123168949319182
        joint_name: panda_joint4
      - position: 0.7940032645557701
        joint_name: panda_joint5
      - position: 2.783300184926384
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -1.457947292965423
allowed_planning_time: 60
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_acceleration_scaling_factor: 0
group_name: panda_arm