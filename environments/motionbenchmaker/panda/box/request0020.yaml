num_planning_attempts: 2
group_name: panda_arm
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.2967405921065777
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.7628
      - position: -0.6433327215728258
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.273052369083105
      - joint_name: panda_joint5
        position: 1.504363075238891
      - position: 2.503010529521522
        joint_name: panda_joint6
      - position: -1.478480755789757
        joint_name: panda_joint7
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]