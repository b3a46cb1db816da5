workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.5651581388924053
      - joint_name: panda_joint2
        position: 1.7628
      - position: 0.5413169927688444
        joint_name: panda_joint3
      - position: -1.062112646053599
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -1.117293923576857
      - joint_name: panda_joint6
        position: 2.554374075694327
      - position: -0.1735779023418576
        joint_name: panda_joint7
group_name: panda_arm
planner_id: BKPIECEGood
allowed_planning_time: 60
max_velocity_scaling_factor: 0
num_planning_attempts: 2