max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.8558277827521973
      - position: -1.051162676565064
        joint_name: panda_joint2
      - position: 2.014897694991062
        joint_name: panda_joint3
      - position: -1.220246015444263
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.897299387402346
      - position: 2.912938954447847
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.453988817666759
allowed_planning_time: 60
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
group_name: panda_arm
max_velocity_scaling_factor: 0
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]