group_name: panda_arm
num_planning_attempts: 2
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.736498720112715
      - position: 1.7628
        joint_name: panda_joint2
      - position: 0.2943281876671013
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.9253428998181079
      - position: -0.5881297883312807
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.614304951156621
      - joint_name: panda_joint7
        position: -0.8073108483569574
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""