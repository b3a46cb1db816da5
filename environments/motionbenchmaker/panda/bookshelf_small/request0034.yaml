planner_id: BKPIECEGood
allowed_planning_time: 60
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
group_name: panda_arm
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.346972088249559
      - joint_name: panda_joint2
        position: -0.4376579135357644
      - position: -1.90271884460393
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.509365935538552
      - joint_name: panda_joint5
        position: -2.337688459476402
      - joint_name: panda_joint6
        position: 2.918585441834121
      - position: -0.4299025896591481
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""