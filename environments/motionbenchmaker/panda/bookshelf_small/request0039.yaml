max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.709336083518109
      - joint_name: panda_joint2
        position: -0.222366362392731
      - joint_name: panda_joint3
        position: 2.610988475741802
      - joint_name: panda_joint4
        position: -1.547969515367406
      - joint_name: panda_joint5
        position: -1.140336470490524
      - joint_name: panda_joint6
        position: 3.669089266562441
      - position: -1.137268243367709
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
group_name: panda_arm
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
planner_id: BKPIECEGood