planner_id: BKPIECEGood
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
max_velocity_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.444241437164179
      - position: -1.7628
        joint_name: panda_joint2
      - position: -2.84927123464556
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.9083625431149762
      - joint_name: panda_joint5
        position: -0.5995722610059274
      - position: 2.602306687448561
        joint_name: panda_joint6
      - position: -0.492657245202591
        joint_name: panda_joint7
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""