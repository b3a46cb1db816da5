allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.5741350338079856
      - joint_name: panda_joint2
        position: 1.29150955496838
      - position: -0.5239350016848257
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.3986305123976096
      - joint_name: panda_joint5
        position: 1.785519768706347
      - joint_name: panda_joint6
        position: 3.38470906617872
      - joint_name: panda_joint7
        position: 2.652729446903934
group_name: panda_arm
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""