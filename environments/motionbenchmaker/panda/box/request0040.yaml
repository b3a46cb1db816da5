max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
group_name: panda_arm
allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
goal_constraints:
  - joint_constraints:
      - position: 1.175478479710118
        joint_name: panda_joint1
      - position: 1.7628
        joint_name: panda_joint2
      - position: 0.2300681356762919
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.01774800822841
      - position: -0.6078383162213276
        joint_name: panda_joint5
      - position: 2.723935371901536
        joint_name: panda_joint6
      - position: -0.5927633002142264
        joint_name: panda_joint7
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
num_planning_attempts: 2