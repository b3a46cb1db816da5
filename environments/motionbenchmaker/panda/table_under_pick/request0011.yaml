allowed_planning_time: 60
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
group_name: panda_arm
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [-0.3430427489091575, 1.7628, -1.145478207754498, -1.381674962134881, -2.032051852011221, 2.6177927818764, 1.30827352460826, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.6198343069613653
      - joint_name: panda_joint2
        position: 1.041621202795985
      - joint_name: panda_joint3
        position: -1.15559333352975
      - joint_name: panda_joint4
        position: -1.104495021059877
      - position: -2.897206616879473
        joint_name: panda_joint5
      - position: 3.036965837074627
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.455743073763694