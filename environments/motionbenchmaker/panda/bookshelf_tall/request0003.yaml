goal_constraints:
  - joint_constraints:
      - position: 1.362684929085386
        joint_name: panda_joint1
      - position: 1.275411022709716
        joint_name: panda_joint2
      - position: -0.6703209763203783
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.085385540909184
      - position: -2.897228201794829
        joint_name: panda_joint5
      - position: 2.524890504904923
        joint_name: panda_joint6
      - position: 1.231053938878061
        joint_name: panda_joint7
group_name: panda_arm
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]