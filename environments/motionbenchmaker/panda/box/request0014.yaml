workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - position: -1.068799473727581
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.704230211158711
      - position: -0.2273874104605897
        joint_name: panda_joint3
      - position: -1.091154799096806
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 0.6223465611038215
      - position: 2.737779417540591
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -1.007977590195106
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
num_planning_attempts: 2
group_name: panda_arm
max_velocity_scaling_factor: 0
allowed_planning_time: 60