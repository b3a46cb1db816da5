start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -2.82787151447248
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.149521218687767
      - joint_name: panda_joint3
        position: -2.869888709107702
      - position: -0.671679044998361
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.71656199867326
      - joint_name: panda_joint6
        position: 2.850060651891311
      - joint_name: panda_joint7
        position: 0.1293092468745187
num_planning_attempts: 2
max_velocity_scaling_factor: 0
allowed_planning_time: 60
group_name: panda_arm
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood