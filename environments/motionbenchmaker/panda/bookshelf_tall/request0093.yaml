planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 2.427762003587373
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.8627231230134322
      - position: -2.862102641539268
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.719711601964673
      - position: -2.840930790161984
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.073447961669068
      - joint_name: panda_joint7
        position: 0.4240244060382884
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
group_name: panda_arm