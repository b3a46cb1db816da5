allowed_planning_time: 60
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 0.9061668514270508
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.9461743414947403
      - position: -0.5348898970672725
        joint_name: panda_joint3
      - position: -0.7389912472948177
        joint_name: panda_joint4
      - position: 1.49714965324058
        joint_name: panda_joint5
      - position: 3.223782618171273
        joint_name: panda_joint6
      - position: 2.859238796295778
        joint_name: panda_joint7
num_planning_attempts: 2
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0