allowed_planning_time: 60
group_name: panda_arm
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.051452187577606
      - position: -0.9826898024852906
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -2.416560809180333
      - joint_name: panda_joint4
        position: -1.760057665434456
      - position: 2.273970735721572
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.341597282487798
      - position: 0.7502521496283471
        joint_name: panda_joint7
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
num_planning_attempts: 2