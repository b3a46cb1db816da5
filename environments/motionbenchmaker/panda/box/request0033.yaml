start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
group_name: panda_arm
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.1580250097270275
      - joint_name: panda_joint2
        position: 1.7628
      - joint_name: panda_joint3
        position: 0.4993120566933406
      - joint_name: panda_joint4
        position: -1.239778592424643
      - joint_name: panda_joint5
        position: -1.381878430185914
      - joint_name: panda_joint6
        position: 2.647961006610255
      - joint_name: panda_joint7
        position: 0.1099458482079384
num_planning_attempts: 2