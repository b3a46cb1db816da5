group_name: panda_arm
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.596615778646634
        joint_name: panda_joint1
      - position: -1.741893762759044
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.851797988485021
      - joint_name: panda_joint4
        position: -1.098328880731797
      - position: 0.7931157019315496
        joint_name: panda_joint5
      - position: 2.739407604217526
        joint_name: panda_joint6
      - position: -1.520090239834487
        joint_name: panda_joint7
planner_id: BKPIECEGood
num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]