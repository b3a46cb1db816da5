workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
group_name: panda_arm
num_planning_attempts: 2
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.261077831051282
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.698489262404563
      - position: 1.674097736527476
        joint_name: panda_joint3
      - position: -0.8856431869412561
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -0.1696495953133358
      - joint_name: panda_joint6
        position: 3.723824485793413
      - position: 2.364364201103001
        joint_name: panda_joint7
allowed_planning_time: 60