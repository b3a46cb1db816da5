planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
group_name: panda_arm
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 2.198712166704168
        joint_name: panda_joint1
      - position: -1.118851844291705
        joint_name: panda_joint2
      - position: 2.106816599832607
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.8933382485030713
      - position: 2.8973
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.94673665791906
      - position: 1.910797426760071
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [2.428884637672455, -1.498486683327215, 2.288490335730727, -1.499758945971883, -2.561866839716523, 2.237036453228928, 1.382761225407321, 0.065, 0.065]
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2