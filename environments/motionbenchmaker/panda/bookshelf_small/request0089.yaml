planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
max_acceleration_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 1.391953117308274
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.7628
      - position: -1.526137155727819
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.436050751710327
      - position: -2.73470773626156
        joint_name: panda_joint5
      - position: 2.841081461357743
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 2.130012774254482
num_planning_attempts: 2
max_velocity_scaling_factor: 0