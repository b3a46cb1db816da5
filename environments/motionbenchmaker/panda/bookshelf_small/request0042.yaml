max_velocity_scaling_factor: 0
group_name: panda_arm
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
num_planning_attempts: 2
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.7800186786342781
      - position: 0.3455147983411817
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.2886234267413625
      - joint_name: panda_joint4
        position: -1.206510565768807
      - position: 1.393032037746621
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.714047043964453
      - position: 2.445165613175464
        joint_name: panda_joint7
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]