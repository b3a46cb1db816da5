allowed_planning_time: 60
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
group_name: panda_arm
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.560753874450704
      - position: 1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.5175101630573326
      - position: -1.121794024090367
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 1.164714089773336
      - position: 2.596759942181852
        joint_name: panda_joint6
      - position: -1.239662602711022
        joint_name: panda_joint7
num_planning_attempts: 2