max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0.1658663716538122, 1.704729185118269, -0.8865033377257567, -0.903189174789587, -2.310733861267726, 2.491811821987135, 1.100934269099492, 0.065, 0.065]
group_name: panda_arm
allowed_planning_time: 60
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.1024816988761386
        joint_name: panda_joint1
      - position: 1.218171853236047
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.8661799389691858
      - position: -0.475041134107761
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -1.849717425920229
      - joint_name: panda_joint6
        position: 3.176342287960723
      - joint_name: panda_joint7
        position: 0.2908607146717762