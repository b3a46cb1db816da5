allowed_planning_time: 60
group_name: panda_arm
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
num_planning_attempts: 2
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.587799352247051
      - position: 1.450033514389372
        joint_name: panda_joint2
      - position: -0.7492549468018108
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.8311095011641335
      - joint_name: panda_joint5
        position: 2.891613776503601
      - position: 2.292542559494176
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.702329933953122