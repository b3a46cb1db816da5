goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.221240415701754
      - position: -1.118129292100185
        joint_name: panda_joint2
      - position: 2.099861198970094
        joint_name: panda_joint3
      - position: -1.035830399811088
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.877800133795027
      - position: 2.933911011500907
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.417116321544138
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0.3772849600634944, 1.563158503402739, 0.05779538569973861, -0.8897824785974472, -2.89697659021007, 2.232429358105633, 0.5750528252237216, 0.065, 0.065]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood