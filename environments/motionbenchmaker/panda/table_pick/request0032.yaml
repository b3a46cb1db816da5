goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.1054362293336927
      - joint_name: panda_joint2
        position: 1.076964073326781
      - joint_name: panda_joint3
        position: -1.033834373191109
      - joint_name: panda_joint4
        position: -1.08025009533616
      - joint_name: panda_joint5
        position: -2.8973
      - position: 2.925467589995654
        joint_name: panda_joint6
      - position: 1.40492365067501
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: panda_arm
max_velocity_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]