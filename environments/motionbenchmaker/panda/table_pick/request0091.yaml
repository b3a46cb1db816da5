start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
allowed_planning_time: 60
num_planning_attempts: 2
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: 0.3753322218904219
        joint_name: panda_joint1
      - position: 1.008165966241609
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.0249854842937162
      - joint_name: panda_joint4
        position: -0.9061913709970574
      - joint_name: panda_joint5
        position: -2.8973
      - joint_name: panda_joint6
        position: 2.784730836719393
      - position: 0.5347160145702639
        joint_name: panda_joint7
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
group_name: panda_arm