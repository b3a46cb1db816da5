workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: panda_arm
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.232855969620669
      - joint_name: panda_joint2
        position: -1.7628
      - joint_name: panda_joint3
        position: 2.675226991178433
      - position: -1.127092091840047
        joint_name: panda_joint4
      - position: 1.161648221478303
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.629249090444277
      - joint_name: panda_joint7
        position: -1.244129790376526
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]