num_planning_attempts: 2
max_velocity_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.689333321616335
      - joint_name: panda_joint2
        position: 1.421960755776684
      - joint_name: panda_joint3
        position: 1.509793835593644
      - joint_name: panda_joint4
        position: -1.083119359261349
      - joint_name: panda_joint5
        position: 0.1852416735198862
      - joint_name: panda_joint6
        position: 3.692976036791339
      - joint_name: panda_joint7
        position: 2.324958199646833
group_name: panda_arm