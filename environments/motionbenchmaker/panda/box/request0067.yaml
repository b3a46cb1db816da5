num_planning_attempts: 2
group_name: panda_arm
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.6611288205340371
      - joint_name: panda_joint2
        position: 1.685711504655178
      - position: -0.3880034896449052
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.236602951828881
      - position: 1.075051344742152
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.709467657662711
      - joint_name: panda_joint7
        position: -1.234006824282784
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]