goal_constraints:
  - joint_constraints:
      - position: 1.221048730714808
        joint_name: panda_joint1
      - position: 0.8264836574785673
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.1547585391304226
      - joint_name: panda_joint4
        position: -1.268751306300212
      - joint_name: panda_joint5
        position: -2.897296263260891
      - joint_name: panda_joint6
        position: 2.594875753835608
      - position: 0.4615370473879734
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
allowed_planning_time: 60
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
num_planning_attempts: 2