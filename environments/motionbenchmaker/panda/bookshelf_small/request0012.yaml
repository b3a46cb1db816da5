max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 0.2915912162054137
        joint_name: panda_joint1
      - position: 0.9463912610932286
        joint_name: panda_joint2
      - position: -1.161928414315717
        joint_name: panda_joint3
      - position: -1.634465387482048
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.897299840900604
      - joint_name: panda_joint6
        position: 2.678175580112281
      - joint_name: panda_joint7
        position: 1.420982622213727
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
group_name: panda_arm
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]