num_planning_attempts: 2
max_velocity_scaling_factor: 0
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: panda_arm
start_state:
  joint_state:
    position: [0.6047691093072356, 1.702913076216233, 0.738053788136489, -1.009575094434392, 2.58247424167207, 2.275570580645925, 0.3573104582201878, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.719441248439128
      - position: -1.762373969717707
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.091215047105217
      - position: -0.9657560638445112
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -0.009018981183687361
      - joint_name: panda_joint6
        position: 3.699343621590156
      - joint_name: panda_joint7
        position: -0.2648538803347683