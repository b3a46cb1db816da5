allowed_planning_time: 60
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -1.279056165457772
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.21208708210941
      - joint_name: panda_joint3
        position: 1.149742871777395
      - position: -1.129904311588059
        joint_name: panda_joint4
      - position: 0.2171738995385325
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.750855903732693
      - joint_name: panda_joint7
        position: 2.714119557210102
group_name: panda_arm
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2