workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.471787769209529
      - joint_name: panda_joint2
        position: 0.4840552238938056
      - position: -0.6089293306425361
        joint_name: panda_joint3
      - position: -1.60818815759416
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.54636263613084
      - joint_name: panda_joint6
        position: 2.513420721287758
      - position: 1.57237372596233
        joint_name: panda_joint7
allowed_planning_time: 60
group_name: panda_arm
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
planner_id: BKPIECEGood