start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
group_name: panda_arm
allowed_planning_time: 60
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: 0.4609084179601959
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.067277694366736
      - position: -1.134344091109966
        joint_name: panda_joint3
      - position: -1.067924150369725
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.8973
      - joint_name: panda_joint6
        position: 3.024938922123015
      - position: 1.45886158224257
        joint_name: panda_joint7