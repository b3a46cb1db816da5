max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - position: 1.398816638940418
        joint_name: panda_joint1
      - position: 1.638836584945099
        joint_name: panda_joint2
      - position: -1.550294357281147
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.080039644664502
      - joint_name: panda_joint5
        position: -2.802997251794598
      - position: 2.964677264259744
        joint_name: panda_joint6
      - position: 2.067188536656024
        joint_name: panda_joint7
planner_id: BKPIECEGood
num_planning_attempts: 2
group_name: panda_arm
max_velocity_scaling_factor: 0
allowed_planning_time: 60