group_name: panda_arm
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 0.3640739153853161
        joint_name: panda_joint1
      - position: 1.613619303932972
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.01345924227354489
      - position: -1.249770965857976
        joint_name: panda_joint4
      - position: 0.06633207141367466
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.862164419132805
      - joint_name: panda_joint7
        position: -0.7103854854593024
allowed_planning_time: 60
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]