allowed_planning_time: 60
max_velocity_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.5934210284358019
      - joint_name: panda_joint2
        position: 1.719044329143214
      - position: -2.434493813345432
        joint_name: panda_joint3
      - position: -0.1226676153264206
        joint_name: panda_joint4
      - position: -2.686472268751693
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.276765216698526
      - joint_name: panda_joint7
        position: 2.774823375548937
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]