num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
group_name: panda_arm
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.6022297569956127
      - joint_name: panda_joint2
        position: 1.7628
      - joint_name: panda_joint3
        position: 0.1706299306100401
      - position: -1.010772255326526
        joint_name: panda_joint4
      - position: -0.4721752729647289
        joint_name: panda_joint5
      - position: 2.742587825988946
        joint_name: panda_joint6
      - position: -0.6665441026034019
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]