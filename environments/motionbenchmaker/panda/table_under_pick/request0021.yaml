num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.7720542112431075
      - position: 1.30873702738656
        joint_name: panda_joint2
      - position: -1.28367112600606
        joint_name: panda_joint3
      - position: -0.7873530142179137
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.507245194878088
      - joint_name: panda_joint6
        position: 3.125918889884753
      - position: 1.338076085690604
        joint_name: panda_joint7
group_name: panda_arm
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [-0.1531518993476103, 1.7628, 0.8137125374778138, -0.9020564782311142, 2.80087497619981, 2.217451642578167, 0.1643860773233429, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []