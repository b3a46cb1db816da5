group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: -0.2990147589533954
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.9582823626345738
      - position: -0.2794612165994955
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.49416171218351
      - joint_name: panda_joint5
        position: -2.802131969059111
      - joint_name: panda_joint6
        position: 2.300891634309278
      - joint_name: panda_joint7
        position: 0.7793443160221847
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
num_planning_attempts: 2
allowed_planning_time: 60