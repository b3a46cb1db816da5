num_planning_attempts: 2
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -1.343077486109584
        joint_name: panda_joint1
      - position: 1.7628
        joint_name: panda_joint2
      - position: 0.4099318689066774
        joint_name: panda_joint3
      - position: -1.037302488005175
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -0.914227594185016
      - joint_name: panda_joint6
        position: 2.621599687471099
      - position: 0.02452502201109806
        joint_name: panda_joint7
group_name: panda_arm
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood