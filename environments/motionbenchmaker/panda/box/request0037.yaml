start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -1.321309832932517
        joint_name: panda_joint1
      - position: 1.705906073509967
        joint_name: panda_joint2
      - position: 0.1275818734288744
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.223066035711757
      - position: -0.5020119427787894
        joint_name: panda_joint5
      - position: 2.89799419413779
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.4795178758127573
group_name: panda_arm
max_acceleration_scaling_factor: 0