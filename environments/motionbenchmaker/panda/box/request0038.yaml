max_velocity_scaling_factor: 0
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
goal_constraints:
  - joint_constraints:
      - position: -1.594302219236803
        joint_name: panda_joint1
      - position: 1.7628
        joint_name: panda_joint2
      - position: 0.0890527948706389
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.8853706390944835
      - joint_name: panda_joint5
        position: -0.1925046137238637
      - position: 2.643232822986397
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.8522837828480336
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
group_name: panda_arm