planner_id: BKPIECEGood
num_planning_attempts: 2
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
group_name: panda_arm
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.8645826278256984
      - position: 1.7628
        joint_name: panda_joint2
      - position: -0.2249654345584512
        joint_name: panda_joint3
      - position: -0.8858539096475181
        joint_name: panda_joint4
      - position: 0.4620429841759158
        joint_name: panda_joint5
      - position: 2.615411248005412
        joint_name: panda_joint6
      - position: -0.9463304028609273
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]