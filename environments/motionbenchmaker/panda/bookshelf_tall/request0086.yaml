goal_constraints:
  - joint_constraints:
      - position: 0.5958389647837559
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.652016360113499
      - joint_name: panda_joint3
        position: -1.236640227142277
      - position: -0.885729942791597
        joint_name: panda_joint4
      - position: -2.897299998899167
        joint_name: panda_joint5
      - position: 2.456918998556556
        joint_name: panda_joint6
      - position: 1.86506847316353
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60