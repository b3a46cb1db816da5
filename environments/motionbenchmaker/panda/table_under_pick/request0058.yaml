planner_id: BKPIECEGood
allowed_planning_time: 60
num_planning_attempts: 2
group_name: panda_arm
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -2.406772027484691
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.121145811349907
      - position: 2.249311483679634
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.7857683911393831
      - position: -2.462135339195866
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.046488625641435
      - position: 0.8864592842923091
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-2.453592481440427, -1.664783885794089, 2.554271771045967, -0.8067564293482693, -2.364040401630809, 2.414442086915485, 0.827101012990204, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]