num_planning_attempts: 2
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.8005514594072258
      - joint_name: panda_joint2
        position: 1.396847925829143
      - position: -1.387377153953033
        joint_name: panda_joint3
      - position: -0.7946094230192158
        joint_name: panda_joint4
      - position: 2.867491639512961
        joint_name: panda_joint5
      - position: 3.377994816709764
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 2.38841398019809
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
planner_id: BKPIECEGood
group_name: panda_arm
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0