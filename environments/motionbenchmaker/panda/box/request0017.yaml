goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.7601259431662473
      - position: 1.7628
        joint_name: panda_joint2
      - position: 0.4416656702639046
        joint_name: panda_joint3
      - position: -1.105717471396862
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -1.059045089146794
      - position: 2.640572286270214
        joint_name: panda_joint6
      - position: 0.01062613042088
        joint_name: panda_joint7
planner_id: BKPIECEGood
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
num_planning_attempts: 2
group_name: panda_arm
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_velocity_scaling_factor: 0