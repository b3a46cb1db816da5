group_name: panda_arm
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
num_planning_attempts: 2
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
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.011955798533042
      - position: -1.363321718459478
        joint_name: panda_joint2
      - position: -0.6591795791739794
        joint_name: panda_joint3
      - position: -1.164371066887271
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.883752429174894
      - position: 1.885244117631402
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -1.770245406806568
allowed_planning_time: 60
max_acceleration_scaling_factor: 0