workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.719491696830794
      - position: -1.308861772598252
        joint_name: panda_joint2
      - position: 1.587939462874828
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.564509461529256
      - joint_name: panda_joint5
        position: 2.897299793589713
      - joint_name: panda_joint6
        position: 2.284185449696461
      - position: 2.332883561402928
        joint_name: panda_joint7
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
max_velocity_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
group_name: panda_arm