max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.306970473639103
      - joint_name: panda_joint2
        position: 1.20784515499092
      - joint_name: panda_joint3
        position: -1.055932996900411
      - joint_name: panda_joint4
        position: -1.40852286930704
      - joint_name: panda_joint5
        position: -2.8973
      - joint_name: panda_joint6
        position: 2.564797658724071
      - position: 1.54318925933706
        joint_name: panda_joint7
allowed_planning_time: 60
num_planning_attempts: 2
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: panda_arm