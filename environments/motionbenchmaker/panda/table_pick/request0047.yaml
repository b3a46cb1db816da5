max_acceleration_scaling_factor: 0
group_name: panda_arm
allowed_planning_time: 60
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 1.248731751050317
        joint_name: panda_joint1
      - position: 1.570181401912199
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -1.735070480757074
      - position: -0.5335366353516485
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -0.4156158038092781
      - joint_name: panda_joint6
        position: 3.299501917827992
      - position: -0.2217347498690153
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]