num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -1.724213068596604
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.6740076048166466
      - joint_name: panda_joint3
        position: 1.024817800652139
      - position: -1.624850272400607
        joint_name: panda_joint4
      - position: -2.631628218223832
        joint_name: panda_joint5
      - position: 2.419156907885839
        joint_name: panda_joint6
      - position: -0.2033811168900021
        joint_name: panda_joint7
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
max_velocity_scaling_factor: 0
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
group_name: panda_arm
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]