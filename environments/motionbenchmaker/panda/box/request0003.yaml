allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 0.3001632062297494
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.7628
      - position: -0.1142275332431884
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.057589364625067
      - position: 0.3558210342614365
        joint_name: panda_joint5
      - position: 2.7957614448172
        joint_name: panda_joint6
      - position: -1.041591565345444
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
num_planning_attempts: 2
planner_id: BKPIECEGood