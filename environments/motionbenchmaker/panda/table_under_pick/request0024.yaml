planner_id: BKPIECEGood
group_name: panda_arm
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -2.592772642060696
        joint_name: panda_joint1
      - position: -1.222174175251334
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.916757536085445
      - position: -1.202796252329001
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.799974432714785
      - position: 2.896521565723628
        joint_name: panda_joint6
      - position: 1.545199389174044
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [-2.567122704964135, -1.7628, 2.247202810017318, -1.345428872114354, -2.189027008099892, 2.318142331048931, 1.292014673794844, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
allowed_planning_time: 60