group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: -2.712590770585727
        joint_name: panda_joint1
      - position: -1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -2.849600793359647
      - position: -0.880769495508386
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -0.5587654019416638
      - position: 2.58874261320597
        joint_name: panda_joint6
      - position: -0.7138268608046676
        joint_name: panda_joint7
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
num_planning_attempts: 2
planner_id: BKPIECEGood