group_name: panda_arm
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.3153752053827696
      - position: 1.052126755935003
        joint_name: panda_joint2
      - position: -0.9837073386500096
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.099335726075551
      - position: -2.716436530717084
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.919089227621366
      - position: 1.182514750553997
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
num_planning_attempts: 2
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
allowed_planning_time: 60