planner_id: BKPIECEGood
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -1.901864813469374
        joint_name: panda_joint1
      - position: -1.762799986492043
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.848376907937801
      - joint_name: panda_joint4
        position: -2.344204658913263
      - joint_name: panda_joint5
        position: -2.796697457927976
      - position: 1.801372527490376
        joint_name: panda_joint6
      - position: 2.297872648781044
        joint_name: panda_joint7
group_name: panda_arm
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []