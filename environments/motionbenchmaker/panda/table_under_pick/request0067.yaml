allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-1.10581542649598, 1.462005730334923, -0.4882225170585979, -1.044081778865768, -2.774240163578659, 2.328556879295887, 1.029763300084692, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
group_name: panda_arm
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -1.778331572400138
        joint_name: panda_joint1
      - position: 1.05483116174438
        joint_name: panda_joint2
      - position: 0.6225831032622579
        joint_name: panda_joint3
      - position: -0.7011100785266587
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.894301206221965
      - position: 3.033660961575436
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.007729059675877238
num_planning_attempts: 2