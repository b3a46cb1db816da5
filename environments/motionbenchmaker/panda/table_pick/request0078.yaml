planner_id: BKPIECEGood
group_name: panda_arm
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.04836324977836023
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.314097533042946
      - position: 0.04741872215366066
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.5221114070630507
      - position: -2.870232227823045
        joint_name: panda_joint5
      - position: 2.864825613135645
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.4818918320565458
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
num_planning_attempts: 2
allowed_planning_time: 60