planner_id: BKPIECEGood
group_name: panda_arm
max_velocity_scaling_factor: 0
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.949212635723627
      - position: -0.07368116527987305
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -2.65842671323437
      - position: -2.176401885778593
        joint_name: panda_joint4
      - position: 2.551454511883877
        joint_name: panda_joint5
      - position: 2.391306721987028
        joint_name: panda_joint6
      - position: 1.199365052543149
        joint_name: panda_joint7
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []