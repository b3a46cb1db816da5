goal_constraints:
  - joint_constraints:
      - position: -1.182999670566448
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.9951756346092618
      - position: 0.6793509074635604
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.075907188281363
      - position: -2.896935602072394
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.685828189037368
      - joint_name: panda_joint7
        position: 0.007969524382989228
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
max_velocity_scaling_factor: 0
group_name: panda_arm
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60