group_name: panda_arm
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.463091647152432
      - joint_name: panda_joint2
        position: 0.9863354606112419
      - joint_name: panda_joint3
        position: 0.6130815040956875
      - position: -1.712696272229297
        joint_name: panda_joint4
      - position: -2.897298356529462
        joint_name: panda_joint5
      - position: 1.976183974555393
        joint_name: panda_joint6
      - position: 0.1695238870715159
        joint_name: panda_joint7
allowed_planning_time: 60
max_velocity_scaling_factor: 0
num_planning_attempts: 2