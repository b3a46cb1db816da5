max_velocity_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.633306132179992
      - position: 0.8030337375037219
        joint_name: panda_joint2
      - position: 0.545779459387784
        joint_name: panda_joint3
      - position: -1.484068998297683
        joint_name: panda_joint4
      - position: -0.1137468558247055
        joint_name: panda_joint5
      - position: 3.7525
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -2.638407689253316
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
allowed_planning_time: 60
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0