start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-0.4902817145716399, 1.7628, 0.8528159182469461, -1.035577479114786, 2.596230940226895, 2.246650387799474, 0.2067995101065394, 0.065, 0.065]
planner_id: BKPIECEGood
group_name: panda_arm
allowed_planning_time: 60
num_planning_attempts: 2
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.8973
      - joint_name: panda_joint2
        position: -0.9470443673313934
      - joint_name: panda_joint3
        position: 2.780726447514405
      - position: -0.9544875584756092
        joint_name: panda_joint4
      - position: -2.83169105547968
        joint_name: panda_joint5
      - position: 2.85891137545905
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.7774554416003354