group_name: panda_arm
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -0.8093993744852811
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.757166206369788
      - joint_name: panda_joint3
        position: -1.926677429566279
      - joint_name: panda_joint4
        position: -0.9972905162849612
      - position: 0.07066643905242749
        joint_name: panda_joint5
      - position: 3.742806851934853
        joint_name: panda_joint6
      - position: -0.4397745325506748
        joint_name: panda_joint7