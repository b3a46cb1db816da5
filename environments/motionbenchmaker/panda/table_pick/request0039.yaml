num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.231318043424213
      - position: -1.033832795235732
        joint_name: panda_joint2
      - position: -2.111571214810841
        joint_name: panda_joint3
      - position: -1.314358553164111
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.863328875909266
      - joint_name: panda_joint6
        position: 2.473555887293165
      - joint_name: panda_joint7
        position: -0.2773744393878489
max_velocity_scaling_factor: 0
group_name: panda_arm