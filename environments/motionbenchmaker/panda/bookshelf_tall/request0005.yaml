allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.857400097030574
      - position: 1.614365245919704
        joint_name: panda_joint2
      - position: 2.691062915151425
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.0349734733288
      - position: -2.186374879898567
        joint_name: panda_joint5
      - position: 2.275873378681535
        joint_name: panda_joint6
      - position: -2.505425702673385
        joint_name: panda_joint7
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
group_name: panda_arm
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood