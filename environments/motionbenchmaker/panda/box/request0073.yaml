allowed_planning_time: 60
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.7505803981867625
      - joint_name: panda_joint2
        position: 1.7628
      - joint_name: panda_joint3
        position: -0.3416559318580145
      - joint_name: panda_joint4
        position: -1.181671565286774
      - position: 1.057027958934126
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.764456498207414
      - position: -1.267656539080623
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: panda_arm
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []