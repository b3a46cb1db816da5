workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
group_name: panda_arm
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.505377272187505
      - joint_name: panda_joint2
        position: -1.466293573113953
      - joint_name: panda_joint3
        position: 1.740847626751301
      - position: -0.4512851541621165
        joint_name: panda_joint4
      - position: -2.424328165980516
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.167787772886448
      - joint_name: panda_joint7
        position: 1.442261730427509
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_velocity_scaling_factor: 0