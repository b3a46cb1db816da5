max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
group_name: panda_arm
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -2.795622826640285
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.7628
      - joint_name: panda_joint3
        position: 2.835020393233468
      - position: -1.137764334795931
        joint_name: panda_joint4
      - position: 0.942320422111837
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.762425217311373
      - position: -1.266339020868132
        joint_name: panda_joint7
allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""