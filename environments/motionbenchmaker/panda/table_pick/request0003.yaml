workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.2861184504544079
      - position: 1.47933607598095
        joint_name: panda_joint2
      - position: -1.714793451696593
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.1140751140067105
      - joint_name: panda_joint5
        position: -1.998070751159118
      - position: 3.26756777755126
        joint_name: panda_joint6
      - position: 1.342340250957668
        joint_name: panda_joint7
group_name: panda_arm
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
max_velocity_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2