goal_constraints:
  - joint_constraints:
      - position: -2.286181652719362
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.406450199770869
      - joint_name: panda_joint3
        position: 2.073075716705471
      - position: -1.505756934565123
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.8973
      - position: 2.276936545059129
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.698855690980574
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
group_name: panda_arm
allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]