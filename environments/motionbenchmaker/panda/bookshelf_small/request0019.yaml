start_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
num_planning_attempts: 2
planner_id: BKPIECEGood
group_name: panda_arm
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
allowed_planning_time: 60
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.973947352909348
      - joint_name: panda_joint2
        position: -1.373940195541813
      - joint_name: panda_joint3
        position: -1.630539349183279
      - position: -0.6473991393372414
        joint_name: panda_joint4
      - position: 1.686615447501733
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.260722322574914
      - position: 0.8371726128890095
        joint_name: panda_joint7