workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: -0.9423919320197176
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.747313994908175
      - joint_name: panda_joint3
        position: -0.3973333091627683
      - position: -1.013912056759904
        joint_name: panda_joint4
      - position: 0.867596964277264
        joint_name: panda_joint5
      - position: 2.621839630938485
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -1.257745950810257
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60
num_planning_attempts: 2
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0