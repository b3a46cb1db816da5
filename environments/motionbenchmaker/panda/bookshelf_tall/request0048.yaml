workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: -0.1536297472291523
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.9805422954781925
      - joint_name: panda_joint3
        position: -0.4543677205269858
      - position: -1.555280430199503
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.8973
      - joint_name: panda_joint6
        position: 2.277411252873207
      - joint_name: panda_joint7
        position: 0.9971437736811539
allowed_planning_time: 60
num_planning_attempts: 2
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]