workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
group_name: panda_arm
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.593613147640006
      - position: -0.68448239462004
        joint_name: panda_joint2
      - position: -2.842752894392971
        joint_name: panda_joint3
      - position: -0.7980307239960172
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 0.2543160572104411
      - position: 3.025311619938388
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -2.790376817972404
num_planning_attempts: 2
allowed_planning_time: 60
max_acceleration_scaling_factor: 0