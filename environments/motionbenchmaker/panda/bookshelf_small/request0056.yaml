allowed_planning_time: 60
num_planning_attempts: 2
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: 2.24134816032115
        joint_name: panda_joint1
      - position: -1.461348311207846
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.252064937132184
      - joint_name: panda_joint4
        position: -1.825674520992116
      - position: 2.85199854676854
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 1.887896125323844
      - joint_name: panda_joint7
        position: 2.642955224530083
group_name: panda_arm
max_velocity_scaling_factor: 0