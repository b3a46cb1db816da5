planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.8116417173201385
      - position: 0.8557855017571081
        joint_name: panda_joint2
      - position: 0.5278509677455239
        joint_name: panda_joint3
      - position: -1.206743904369488
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.833703351094636
      - joint_name: panda_joint6
        position: 2.642629184962252
      - position: 0.1227337198934821
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
num_planning_attempts: 2
group_name: panda_arm
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [1.990895511713759, 1.7628, -0.9533442177928312, -1.38206658087487, -2.221642838553526, 2.350834077791095, 1.367034391887371, 0.065, 0.065]
allowed_planning_time: 60