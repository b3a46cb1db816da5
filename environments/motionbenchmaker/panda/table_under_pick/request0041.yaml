goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.702532054917442
      - joint_name: panda_joint2
        position: -0.8228287400659647
      - joint_name: panda_joint3
        position: -2.8973
      - position: -1.00364063611292
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.692150634186373
      - position: 2.85272345638175
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.1745599199812962
num_planning_attempts: 2
planner_id: BKPIECEGood
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
group_name: panda_arm
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0.2785743511480962, 1.576618257824514, -0.8188977670231492, -1.113652119326296, -2.43023022663314, 2.421369080657373, 1.154465202265224, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]