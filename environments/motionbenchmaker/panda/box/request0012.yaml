max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.1137552582141668
      - joint_name: panda_joint2
        position: 1.7628
      - position: -0.0836837011784793
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.013218228401519
      - position: 0.2079022141443556
        joint_name: panda_joint5
      - position: 2.763023158944023
        joint_name: panda_joint6
      - position: -0.7999733247345863
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
allowed_planning_time: 60
planner_id: BKPIECEGood