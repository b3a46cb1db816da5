group_name: panda_arm
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.01295359787648714
      - position: 1.089757826053166
        joint_name: panda_joint2
      - position: -0.929279312531674
        joint_name: panda_joint3
      - position: -1.955047023047837
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.897298904677138
      - joint_name: panda_joint6
        position: 2.096981807211921
      - joint_name: panda_joint7
        position: 1.466115128081703
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0