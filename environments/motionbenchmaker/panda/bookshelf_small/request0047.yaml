max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.9919602724626484
        joint_name: panda_joint1
      - position: -0.9182964564092226
        joint_name: panda_joint2
      - position: 2.393213613283899
        joint_name: panda_joint3
      - position: -2.178456543932115
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.55238470643009
      - position: 2.057291372027795
        joint_name: panda_joint6
      - position: 1.14264888269686
        joint_name: panda_joint7
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
group_name: panda_arm
num_planning_attempts: 2
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]