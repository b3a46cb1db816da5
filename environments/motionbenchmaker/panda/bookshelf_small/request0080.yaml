max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
num_planning_attempts: 2
allowed_planning_time: 60
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -0.7410285992034874
        joint_name: panda_joint1
      - position: -1.504388664539631
        joint_name: panda_joint2
      - position: 1.169391269784216
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.889689256634169
      - position: 2.523232832036837
        joint_name: panda_joint5
      - position: 2.384835985501685
        joint_name: panda_joint6
      - position: 2.8973
        joint_name: panda_joint7
group_name: panda_arm