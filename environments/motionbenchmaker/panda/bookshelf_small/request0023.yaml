max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.4327404842868607
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.3779012505555074
      - position: 1.181619647388487
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -2.267206496151354
      - joint_name: panda_joint5
        position: -0.2161903913131994
      - position: 3.7525
        joint_name: panda_joint6
      - position: -1.821338326704459
        joint_name: panda_joint7
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
num_planning_attempts: 2
group_name: panda_arm