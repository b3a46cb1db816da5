max_acceleration_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 0.5297577809191897
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.703616993418029
      - position: 0.5794514939587523
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.333626612746365
      - position: -1.462016607746214
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.566455038397417
      - joint_name: panda_joint7
        position: -0.05957533008007346
max_velocity_scaling_factor: 0