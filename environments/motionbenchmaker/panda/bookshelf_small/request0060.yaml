max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
group_name: panda_arm
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.2515036195201206
      - joint_name: panda_joint2
        position: 0.7074808445669022
      - joint_name: panda_joint3
        position: 0.4651654715121211
      - position: -2.283620317506996
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.8973
      - joint_name: panda_joint6
        position: 1.839480252849688
      - joint_name: panda_joint7
        position: 0.5404718841909584