max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.475314561808481
      - joint_name: panda_joint2
        position: 1.711438767588564
      - position: -0.06462297301031997
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.140746275968394
      - joint_name: panda_joint5
        position: 0.2544307572045381
      - joint_name: panda_joint6
        position: 2.84321444646763
      - joint_name: panda_joint7
        position: -0.9707423729633549
group_name: panda_arm
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
allowed_planning_time: 60