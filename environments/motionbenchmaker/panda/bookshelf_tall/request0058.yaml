group_name: panda_arm
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.871002734918581
      - joint_name: panda_joint2
        position: -1.561958055639157
      - position: 1.565399947325135
        joint_name: panda_joint3
      - position: -1.163967169240534
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 1.690538042076634
      - joint_name: panda_joint6
        position: 3.132755528298951
      - joint_name: panda_joint7
        position: -2.48011168596768
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
allowed_planning_time: 60
max_velocity_scaling_factor: 0