planner_id: BKPIECEGood
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_velocity_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 0.6146758500547251
        joint_name: panda_joint1
      - position: 0.09720011052879468
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.07339752290114061
      - position: -2.234884798726974
        joint_name: panda_joint4
      - position: -2.418709951573832
        joint_name: panda_joint5
      - position: 2.237894529488334
        joint_name: panda_joint6
      - position: 0.2895063534548179
        joint_name: panda_joint7