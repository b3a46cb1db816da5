max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.274848969115323
      - joint_name: panda_joint2
        position: 1.011508188169334
      - joint_name: panda_joint3
        position: 1.69237002653862
      - position: -1.721527802386101
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 0.02912163024111054
      - position: 3.103416033770199
        joint_name: panda_joint6
      - position: 2.8973
        joint_name: panda_joint7
num_planning_attempts: 2
group_name: panda_arm
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood