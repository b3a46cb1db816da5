start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.8149870054389096
      - joint_name: panda_joint2
        position: 1.017512444205814
      - joint_name: panda_joint3
        position: 0.09625714098816579
      - position: -1.057071016356038
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.8973
      - joint_name: panda_joint6
        position: 2.616988489354312
      - position: 0.4897790863599705
        joint_name: panda_joint7
planner_id: BKPIECEGood
allowed_planning_time: 60
group_name: panda_arm
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2