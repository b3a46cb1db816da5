goal_constraints:
  - joint_constraints:
      - position: -0.5998410523854671
        joint_name: panda_joint1
      - position: 1.742202549807105
        joint_name: panda_joint2
      - position: 0.1785011945479777
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.04451039939287
      - joint_name: panda_joint5
        position: -0.498423809293494
      - position: 2.755881326856287
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.2683275175965989
allowed_planning_time: 60
num_planning_attempts: 2
group_name: panda_arm
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]