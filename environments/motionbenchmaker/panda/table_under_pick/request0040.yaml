max_velocity_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -2.390052043440463
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.37602480062644
      - position: 1.628599870801376
        joint_name: panda_joint3
      - position: -1.235843554780503
        joint_name: panda_joint4
      - position: 2.892413132854904
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.90477844129473
      - joint_name: panda_joint7
        position: 2.402175391188211
group_name: panda_arm
allowed_planning_time: 60
start_state:
  joint_state:
    position: [-1.043048571289998, 1.7628, 1.061514082667275, -1.639897708990045, 2.566636657703372, 2.108258437523818, -0.2130187530698233, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0