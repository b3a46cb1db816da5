planner_id: BKPIECEGood
allowed_planning_time: 60
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: 1.675791183927315
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.04162040853347433
      - position: -1.892655956001459
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -2.046914341956872
      - position: 2.214977270803792
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.443733631372636
      - joint_name: panda_joint7
        position: 1.542330251127021
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2