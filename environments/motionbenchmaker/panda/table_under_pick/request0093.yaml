allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.20799014594411
      - joint_name: panda_joint2
        position: 1.105030067733897
      - joint_name: panda_joint3
        position: -0.9660707834788402
      - joint_name: panda_joint4
        position: -0.9993562246304606
      - joint_name: panda_joint5
        position: -2.89729255059378
      - position: 2.914811113770389
        joint_name: panda_joint6
      - position: 1.376591065045115
        joint_name: panda_joint7
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [1.403962311849721, 1.7628, -0.946713439949829, -1.169508094734239, -2.186908279875613, 2.414961804686121, 1.218995537933861, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
max_velocity_scaling_factor: 0
group_name: panda_arm
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2