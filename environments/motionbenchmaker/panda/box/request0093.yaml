planner_id: BKPIECEGood
group_name: panda_arm
allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.991047636078426
      - joint_name: panda_joint2
        position: 1.7628
      - position: -0.1809753169579432
        joint_name: panda_joint3
      - position: -1.035299192487
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 0.4787573277790427
      - position: 2.760150381767492
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.6360764003132494