max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: -2.290404242818564
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.633677021964938
      - position: 1.889196698919289
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.816812166561811
      - position: -2.896751734945167
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 1.912212789268812
      - position: 2.058255601735977
        joint_name: panda_joint7
allowed_planning_time: 60
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0