allowed_planning_time: 60
planner_id: BKPIECEGood
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
goal_constraints:
  - joint_constraints:
      - position: 0.8327132786490486
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.627412881019476
      - position: 1.260778003121904
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.7269797680441423
      - joint_name: panda_joint5
        position: 2.127262219338277
      - position: 2.879746231801561
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.4341430922732145
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
num_planning_attempts: 2