max_velocity_scaling_factor: 0
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
group_name: panda_arm
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.237538709645063
      - position: -1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.496007395187109
      - position: -1.289748598404688
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 1.505897761442588
      - position: 2.505162995758251
        joint_name: panda_joint6
      - position: -1.749720082791155
        joint_name: panda_joint7
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""