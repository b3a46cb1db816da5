allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.426128502899132
      - joint_name: panda_joint2
        position: -0.6920799329151667
      - joint_name: panda_joint3
        position: -2.403050449919492
      - position: -0.7838341082853043
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -1.65398958961954
      - joint_name: panda_joint6
        position: 2.597728904300445
      - joint_name: panda_joint7
        position: -1.207772502375599
group_name: panda_arm
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]