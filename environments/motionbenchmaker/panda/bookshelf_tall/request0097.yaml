allowed_planning_time: 60
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
group_name: panda_arm
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.303931440583729
      - joint_name: panda_joint2
        position: -1.759621033025672
      - joint_name: panda_joint3
        position: -0.5285229503073349
      - joint_name: panda_joint4
        position: -1.513159575091067
      - position: -2.832059279032144
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 1.992570956957463
      - joint_name: panda_joint7
        position: -1.934867186113419
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2