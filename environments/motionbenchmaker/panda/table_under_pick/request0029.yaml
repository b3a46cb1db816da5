num_planning_attempts: 2
planner_id: BKPIECEGood
group_name: panda_arm
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0.6660772046654576, 1.7628, 0.9949162476314551, -1.481629533862072, 2.570436044898427, 2.108667071885927, -0.08981786639905689, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
goal_constraints:
  - joint_constraints:
      - position: 1.111971393012238
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.584029942933781
      - position: 0.4693778890506701
        joint_name: panda_joint3
      - position: -1.530834080916916
        joint_name: panda_joint4
      - position: -2.831992394587369
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.583296123899271
      - joint_name: panda_joint7
        position: 0.2632348709537329