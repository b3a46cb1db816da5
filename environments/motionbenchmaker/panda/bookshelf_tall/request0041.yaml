max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: 0.6832310873846102
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.221970242505759
      - joint_name: panda_joint3
        position: -0.3310216740313658
      - position: -1.003687290109949
        joint_name: panda_joint4
      - position: -2.481686289698241
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.520693057296465
      - position: 0.5545525203144767
        joint_name: panda_joint7
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: panda_arm
num_planning_attempts: 2
max_acceleration_scaling_factor: 0