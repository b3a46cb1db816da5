planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.8140947857187453
      - position: 1.174490139330913
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.6913903439112418
      - joint_name: panda_joint4
        position: -0.4721955899021179
      - joint_name: panda_joint5
        position: -1.76994248661943
      - position: 3.166764603323786
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.04235335454789878
group_name: panda_arm
num_planning_attempts: 2
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-0.1535718031668823, 1.7628, 1.071726904412935, -1.432338561378943, 2.575292056918872, 2.200897565939618, -0.1304899244819061, 0.065, 0.065]