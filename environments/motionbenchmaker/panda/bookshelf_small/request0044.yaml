allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 2.106751496927266
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.572243538175435
      - joint_name: panda_joint3
        position: -1.975797248025823
      - position: -0.4591663826712266
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.878910245472877
      - joint_name: panda_joint6
        position: 2.84391054734462
      - joint_name: panda_joint7
        position: -0.126421219728804
num_planning_attempts: 2
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""