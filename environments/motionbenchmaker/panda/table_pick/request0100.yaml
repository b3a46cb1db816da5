planner_id: BKPIECEGood
group_name: panda_arm
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -2.562447157465332
        joint_name: panda_joint1
      - position: -1.082980402803629
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -2.896595583936077
      - position: -0.9739420988844836
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.893807768626822
      - joint_name: panda_joint6
        position: 2.627720179694522
      - position: 0.3547431526860103
        joint_name: panda_joint7
num_planning_attempts: 2
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []