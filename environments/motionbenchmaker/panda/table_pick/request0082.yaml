workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.517598390318668
      - joint_name: panda_joint2
        position: 1.208687714409904
      - joint_name: panda_joint3
        position: -0.9942271501371281
      - joint_name: panda_joint4
        position: -0.8268418072868606
      - joint_name: panda_joint5
        position: -2.869205106799394
      - joint_name: panda_joint6
        position: 2.969804335735471
      - joint_name: panda_joint7
        position: 1.420422213843948
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
group_name: panda_arm
allowed_planning_time: 60
max_acceleration_scaling_factor: 0