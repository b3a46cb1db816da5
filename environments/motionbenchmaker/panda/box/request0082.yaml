allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.2049855068529954
      - joint_name: panda_joint2
        position: 1.7628
      - joint_name: panda_joint3
        position: 0.07052981056917992
      - joint_name: panda_joint4
        position: -0.9064131324353562
      - joint_name: panda_joint5
        position: -0.1439408340710283
      - position: 2.662185096870523
        joint_name: panda_joint6
      - position: -0.4947319229473194
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: panda_arm
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
num_planning_attempts: 2