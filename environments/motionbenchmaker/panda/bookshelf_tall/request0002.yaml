planner_id: BKPIECEGood
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -2.248219068517392
        joint_name: panda_joint1
      - position: -0.9339600967100076
        joint_name: panda_joint2
      - position: -2.57997941316753
        joint_name: panda_joint3
      - position: -0.8574121660191493
        joint_name: panda_joint4
      - position: -2.762473349386843
        joint_name: panda_joint5
      - position: 2.93818457020789
        joint_name: panda_joint6
      - position: -0.02991236581120195
        joint_name: panda_joint7
group_name: panda_arm
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]