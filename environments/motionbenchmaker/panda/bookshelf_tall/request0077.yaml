max_velocity_scaling_factor: 0
group_name: panda_arm
planner_id: BKPIECEGood
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.240211654803157
      - position: -0.5717382446728664
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.662027686642654
      - joint_name: panda_joint4
        position: -0.5189478968189165
      - joint_name: panda_joint5
        position: -2.801957331602158
      - joint_name: panda_joint6
        position: 3.651355142065849
      - joint_name: panda_joint7
        position: 0.736074129111184
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []