num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
allowed_planning_time: 60
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.852501694492312
      - position: -0.9677804019720264
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -2.244209366967957
      - position: -1.855912382839217
        joint_name: panda_joint4
      - position: 2.664935453267702
        joint_name: panda_joint5
      - position: 2.363471878850087
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.3818869297840021
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
group_name: panda_arm