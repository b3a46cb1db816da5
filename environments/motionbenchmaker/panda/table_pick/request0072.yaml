max_acceleration_scaling_factor: 0
group_name: panda_arm
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
allowed_planning_time: 60
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
max_velocity_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -2.355844299776038
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.7628
      - position: 1.230505713762993
        joint_name: panda_joint3
      - position: -0.5931637209870149
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.440720302166925
      - joint_name: panda_joint6
        position: 3.220271487409387
      - position: 2.04542693901369
        joint_name: panda_joint7