start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
group_name: panda_arm
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 1.109034113683025
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.029047305681624
      - position: 0.853561921715029
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -2.104133980216265
      - position: -2.8973
        joint_name: panda_joint5
      - position: 1.561377134928178
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.05160822954113449
num_planning_attempts: 2