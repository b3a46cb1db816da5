group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -0.7992602927495535
        joint_name: panda_joint1
      - position: 0.6146737709161942
        joint_name: panda_joint2
      - position: 1.037162007078302
        joint_name: panda_joint3
      - position: -1.600433006949373
        joint_name: panda_joint4
      - position: 2.393650306017981
        joint_name: panda_joint5
      - position: 2.8139215435513
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.9756790839761329