workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: 1.241899707431077
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.06869246297626597
      - position: -2.421266115297683
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.551245964025644
      - position: -2.108690166166508
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.072853255098772
      - joint_name: panda_joint7
        position: -0.2965863543291808
max_acceleration_scaling_factor: 0
group_name: panda_arm
num_planning_attempts: 2
max_velocity_scaling_factor: 0
allowed_planning_time: 60