max_velocity_scaling_factor: 0
allowed_planning_time: 60
group_name: panda_arm
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 0.2479177407647525
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.8487730404821607
      - joint_name: panda_joint3
        position: -2.008044297383487
      - position: -1.846037763173014
        joint_name: panda_joint4
      - position: 2.086116853382429
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.647542681760865
      - joint_name: panda_joint7
        position: 2.618085426253397
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]