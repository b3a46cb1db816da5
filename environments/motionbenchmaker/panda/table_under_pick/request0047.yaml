start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [2.225646694368319, -1.7628, -2.075147460865594, -1.640838364955867, 2.603058229123556, 2.062571279123269, -0.2345309073230163, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
group_name: panda_arm
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.6010197196962289
      - position: 0.6465814885689207
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.8007371484413501
      - position: -1.431872011891111
        joint_name: panda_joint4
      - position: -2.8973
        joint_name: panda_joint5
      - position: 2.822398622858278
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.005610617352792
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]