max_acceleration_scaling_factor: 0
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -2.010263532356
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.7628
      - position: 0.4984211188227808
        joint_name: panda_joint3
      - position: -1.109458789502816
        joint_name: panda_joint4
      - position: -1.13875539528742
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.605624407217161
      - joint_name: panda_joint7
        position: -0.3817461562622096