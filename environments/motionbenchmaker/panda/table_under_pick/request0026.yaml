allowed_planning_time: 60
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.5322766933331807
      - position: 1.335448081177463
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.8541067279802749
      - position: -0.4294629715361403
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -1.905771719601521
      - position: 3.080853572973488
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.3776764965151731
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    position: [0.8126165150365612, 1.7628, -0.7332783012919437, -0.91672373826332, -2.280941745225264, 2.352328023596773, 0.9964697249767588, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]