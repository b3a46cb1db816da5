max_acceleration_scaling_factor: 0
allowed_planning_time: 60
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - position: -0.4333292144331977
        joint_name: panda_joint1
      - position: 1.30011899678435
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.001038493443206618
      - position: -0.382463366671521
        joint_name: panda_joint4
      - position: -2.412812259472407
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.992272965959529
      - joint_name: panda_joint7
        position: 0.06708940105112572
planner_id: BKPIECEGood
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-0.3287806023530854, 1.7628, -0.2043521777455948, -0.6220706964317776, -2.808491398710641, 2.34388711792304, 0.7572256325679492, 0.065, 0.065]
num_planning_attempts: 2