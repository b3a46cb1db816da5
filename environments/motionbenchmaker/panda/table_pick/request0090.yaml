max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
group_name: panda_arm
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 0.2511306182201319
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.095695692910478
      - joint_name: panda_joint3
        position: -0.5318468776689057
      - position: -0.9733841260689641
        joint_name: panda_joint4
      - position: -2.589442663579522
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.756360303998554
      - joint_name: panda_joint7
        position: 0.7487794036830654
allowed_planning_time: 60