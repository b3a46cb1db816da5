goal_constraints:
  - joint_constraints:
      - position: 2.266965213781527
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.6330178800987982
      - joint_name: panda_joint3
        position: -2.1961026292038
      - position: -1.740563480806031
        joint_name: panda_joint4
      - position: 2.34068885232834
        joint_name: panda_joint5
      - position: 2.632463768333176
        joint_name: panda_joint6
      - position: 0.9896230457557713
        joint_name: panda_joint7
planner_id: BKPIECEGood
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
allowed_planning_time: 60
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
group_name: panda_arm