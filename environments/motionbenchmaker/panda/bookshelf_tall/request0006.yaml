max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
max_velocity_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
goal_constraints:
  - joint_constraints:
      - position: -2.487844728548086
        joint_name: panda_joint1
      - position: -0.7956220140937788
        joint_name: panda_joint2
      - position: 1.63680230046212
        joint_name: panda_joint3
      - position: -1.97810103040405
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.8973
      - position: 2.52189840002674
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.783651261184425