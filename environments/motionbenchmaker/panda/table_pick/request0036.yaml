group_name: panda_arm
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.1474690212590772
      - joint_name: panda_joint2
        position: 0.6605962343964954
      - position: 0.4830614659550507
        joint_name: panda_joint3
      - position: -1.350470106273997
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.816736971138077
      - position: 2.698061735691586
        joint_name: panda_joint6
      - position: 0.1975177623229781
        joint_name: panda_joint7
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]