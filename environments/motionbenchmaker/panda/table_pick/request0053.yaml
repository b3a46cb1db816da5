workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 1.060823445589372
        joint_name: panda_joint1
      - position: 1.13060749935383
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.7461275833622673
      - joint_name: panda_joint4
        position: -1.055099955818511
      - position: -2.897155229528164
        joint_name: panda_joint5
      - position: 2.719636061697411
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.227005852696772
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
num_planning_attempts: 2
max_velocity_scaling_factor: 0