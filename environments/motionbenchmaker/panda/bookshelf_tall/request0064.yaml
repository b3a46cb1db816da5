goal_constraints:
  - joint_constraints:
      - position: 1.044851085484426
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.6184266981278423
      - joint_name: panda_joint3
        position: -1.199403070090472
      - position: -1.791139190516624
        joint_name: panda_joint4
      - position: 2.896998206675183
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.57077913765209
      - position: 1.563590807714206
        joint_name: panda_joint7
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
group_name: panda_arm
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
allowed_planning_time: 60