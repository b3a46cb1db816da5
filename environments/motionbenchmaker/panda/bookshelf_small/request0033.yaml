start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.778168356855008
      - position: 0.9051903800087452
        joint_name: panda_joint2
      - position: 0.9159951283307999
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -2.009093103904856
      - joint_name: panda_joint5
        position: 2.527690074474683
      - position: 2.319255866416015
        joint_name: panda_joint6
      - position: 0.4734911007106697
        joint_name: panda_joint7
group_name: panda_arm
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
max_velocity_scaling_factor: 0