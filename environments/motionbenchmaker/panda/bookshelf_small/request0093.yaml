goal_constraints:
  - joint_constraints:
      - position: -2.60746619578133
        joint_name: panda_joint1
      - position: -1.553668382345695
        joint_name: panda_joint2
      - position: -1.905017141827863
        joint_name: panda_joint3
      - position: -1.102859366377996
        joint_name: panda_joint4
      - position: 2.530301770040672
        joint_name: panda_joint5
      - position: 2.736096903778911
        joint_name: panda_joint6
      - position: 0.0434289857436765
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
group_name: panda_arm
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood