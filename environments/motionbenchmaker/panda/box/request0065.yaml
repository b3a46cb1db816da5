num_planning_attempts: 2
planner_id: BKPIECEGood
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.314967213893385
      - position: 1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.3729119096429903
      - joint_name: panda_joint4
        position: -0.9808508863986243
      - position: -0.8045716736156311
        joint_name: panda_joint5
      - position: 2.60873839794949
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.1058942277636297
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""