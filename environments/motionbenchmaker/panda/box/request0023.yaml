num_planning_attempts: 2
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
goal_constraints:
  - joint_constraints:
      - position: 0.7843482558748682
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.7628
      - joint_name: panda_joint3
        position: -0.1124302032674019
      - position: -1.005069446344155
        joint_name: panda_joint4
      - position: 0.2918726009365918
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.765634959268914
      - joint_name: panda_joint7
        position: -0.7859377853393481
planner_id: BKPIECEGood
group_name: panda_arm
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]