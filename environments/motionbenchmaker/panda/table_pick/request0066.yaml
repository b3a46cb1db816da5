max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.2268870840246188
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.596437663565577
      - joint_name: panda_joint3
        position: 1.377682693777801
      - joint_name: panda_joint4
        position: -0.9465223197157374
      - joint_name: panda_joint5
        position: -0.2099920707612751
      - joint_name: panda_joint6
        position: 3.667715018638596
      - joint_name: panda_joint7
        position: 2.70371110581118
num_planning_attempts: 2
allowed_planning_time: 60
group_name: panda_arm
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
max_acceleration_scaling_factor: 0