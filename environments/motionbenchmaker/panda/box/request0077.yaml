planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
allowed_planning_time: 60
group_name: panda_arm
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -1.341103020249599
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.696065720284859
      - joint_name: panda_joint3
        position: 2.897299838517423
      - joint_name: panda_joint4
        position: -1.113553595471485
      - joint_name: panda_joint5
        position: 0.6645720168283993
      - position: 2.737053262880486
        joint_name: panda_joint6
      - position: -1.116590951672927
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_acceleration_scaling_factor: 0