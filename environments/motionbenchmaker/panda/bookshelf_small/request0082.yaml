group_name: panda_arm
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
allowed_planning_time: 60
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.9232728812989266
      - position: -1.065369856722672
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -1.823619779657924
      - joint_name: panda_joint4
        position: -1.35611003390456
      - joint_name: panda_joint5
        position: 0.141086478647775
      - position: 3.410039105285497
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 2.772066551609404
max_velocity_scaling_factor: 0