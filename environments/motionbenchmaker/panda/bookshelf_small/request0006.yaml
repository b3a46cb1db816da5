max_acceleration_scaling_factor: 0
group_name: panda_arm
num_planning_attempts: 2
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.9741879657271794
      - position: 1.761225783586644
        joint_name: panda_joint2
      - position: 1.447389405051962
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.8146361889001239
      - position: 2.426343407376363
        joint_name: panda_joint5
      - position: 2.802273301569798
        joint_name: panda_joint6
      - position: -0.09270606562717
        joint_name: panda_joint7