allowed_planning_time: 60
max_velocity_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: -1.783109290823186
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.637608262071548
      - joint_name: panda_joint3
        position: -2.72042235343094
      - position: -1.384582116080848
        joint_name: panda_joint4
      - position: -2.89729996252967
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 1.710813623644147
      - position: -2.826943168343723
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
num_planning_attempts: 2