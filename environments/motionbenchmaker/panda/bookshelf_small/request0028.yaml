workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.925268220282945
      - joint_name: panda_joint2
        position: -1.676819416743334
      - position: 1.934543336553568
        joint_name: panda_joint3
      - position: -1.485106363450445
        joint_name: panda_joint4
      - position: 0.6879444063299124
        joint_name: panda_joint5
      - position: 3.7525
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -1.480790190874137
num_planning_attempts: 2
planner_id: BKPIECEGood
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
group_name: panda_arm