workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 0.6364282605877165
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.7628
      - joint_name: panda_joint3
        position: 0.2881408850339022
      - joint_name: panda_joint4
        position: -1.039971529686586
      - joint_name: panda_joint5
        position: -0.7086554736152901
      - joint_name: panda_joint6
        position: 2.71057435945391
      - position: -0.4873536233248798
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60