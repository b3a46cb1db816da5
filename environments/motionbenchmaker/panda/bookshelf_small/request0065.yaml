max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 2.555562706579973
        joint_name: panda_joint1
      - position: 0.1932869378941318
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -1.979360225877024
      - position: -2.051245852523964
        joint_name: panda_joint4
      - position: -2.438906856728829
        joint_name: panda_joint5
      - position: 2.701159879123346
        joint_name: panda_joint6
      - position: 0.309664390606339
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
group_name: panda_arm