planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -2.8973
        joint_name: panda_joint1
      - position: -1.590770609947961
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.904453428193507
      - position: -1.335166668685381
        joint_name: panda_joint4
      - position: -2.636237330747607
        joint_name: panda_joint5
      - position: 2.566588819693145
        joint_name: panda_joint6
      - position: 1.705435264774071
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
group_name: panda_arm
num_planning_attempts: 2
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]