max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [-2.278940011958684, -1.7628, 2.011309158651964, -1.040980261274867, -2.157837680428333, 2.600591406460608, 1.255650132609216, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 2.8973
        joint_name: panda_joint1
      - position: -0.9559158528916395
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -2.353271489622284
      - position: -1.033191889306817
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.686363903254812
      - position: 2.723099227524181
        joint_name: panda_joint6
      - position: -0.2658624478351763
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
group_name: panda_arm
num_planning_attempts: 2
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]