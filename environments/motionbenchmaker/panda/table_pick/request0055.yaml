start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
group_name: panda_arm
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.5604827604011741
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.494216216950994
      - joint_name: panda_joint3
        position: -1.557720696488789
      - joint_name: panda_joint4
        position: -1.000804185566027
      - position: 2.886320676037113
        joint_name: panda_joint5
      - position: 2.974126434875662
        joint_name: panda_joint6
      - position: 2.544374233833419
        joint_name: panda_joint7
allowed_planning_time: 60