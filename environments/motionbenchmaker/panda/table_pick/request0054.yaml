max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.02098150165229
      - position: 1.758238831245055
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.744198409390361
      - position: -0.9547785540548072
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -0.2093949486311833
      - joint_name: panda_joint6
        position: 3.72621575000586
      - joint_name: panda_joint7
        position: 2.30504153052203
num_planning_attempts: 2
allowed_planning_time: 60
group_name: panda_arm
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]