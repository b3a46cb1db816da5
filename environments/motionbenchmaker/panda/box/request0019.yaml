planner_id: BKPIECEGood
allowed_planning_time: 60
group_name: panda_arm
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
goal_constraints:
  - joint_constraints:
      - position: -0.3423540637805381
        joint_name: panda_joint1
      - position: 1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.05819828794524291
      - position: -1.07056556157326
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -0.1602454092521715
      - position: 2.833443809559926
        joint_name: panda_joint6
      - position: -0.5111937359014876
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
num_planning_attempts: 2