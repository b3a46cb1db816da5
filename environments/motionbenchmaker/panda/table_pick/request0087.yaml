planner_id: BKPIECEGood
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
goal_constraints:
  - joint_constraints:
      - position: -1.540730839594339
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.227291239014091
      - position: 2.039475398072368
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.6431254858290693
      - joint_name: panda_joint5
        position: -0.946937779273813
      - position: 3.188121493687019
        joint_name: panda_joint6
      - position: -0.4092768969775367
        joint_name: panda_joint7
group_name: panda_arm