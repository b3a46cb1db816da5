goal_constraints:
  - joint_constraints:
      - position: 0.6294541187692889
        joint_name: panda_joint1
      - position: 0.7309716824956918
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -1.760673232889453
      - position: -1.534428534465365
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.00471133114155
      - position: 2.634771367716824
        joint_name: panda_joint6
      - position: 2.693513463240514
        joint_name: panda_joint7
num_planning_attempts: 2
group_name: panda_arm
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
planner_id: BKPIECEGood
allowed_planning_time: 60