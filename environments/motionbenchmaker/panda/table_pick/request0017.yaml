allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.5175593975499044
      - position: 1.722358475280621
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.967438152616
      - position: -0.479805203566709
        joint_name: panda_joint4
      - position: -0.300364370587732
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.498936299645376
      - joint_name: panda_joint7
        position: 2.226934456209169
group_name: panda_arm
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0