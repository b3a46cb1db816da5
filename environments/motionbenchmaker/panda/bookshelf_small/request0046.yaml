allowed_planning_time: 60
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: -1.618006515159221
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.533026599642043
      - joint_name: panda_joint3
        position: 1.083958947208491
      - position: -1.369097188294375
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 1.685750967245073
      - position: 2.677647018045541
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.8222673304504936
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]