goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.900721517684322
      - position: 1.72032796847494
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.77872573485561
      - position: -1.027485957676931
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -0.08953685617072324
      - position: 3.710724957534072
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 2.179020492816005
num_planning_attempts: 2
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
group_name: panda_arm
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
planner_id: BKPIECEGood