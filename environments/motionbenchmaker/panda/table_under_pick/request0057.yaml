planner_id: BKPIECEGood
num_planning_attempts: 2
group_name: panda_arm
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.8464172116722597
      - joint_name: panda_joint2
        position: 1.226049698884881
      - position: -0.9788516982247347
        joint_name: panda_joint3
      - position: -0.6660638970864242
        joint_name: panda_joint4
      - position: -2.847541062197741
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.06908367339378
      - position: 1.390209813338332
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    position: [-0.8485001804487363, 1.584649104292921, -0.5982214924609373, -1.063196329673633, -2.582758380652818, 2.284826045598453, 1.060040692223179, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]