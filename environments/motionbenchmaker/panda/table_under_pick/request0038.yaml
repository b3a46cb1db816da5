workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
num_planning_attempts: 2
group_name: panda_arm
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.606659617910295
      - position: -1.104627671119538
        joint_name: panda_joint2
      - position: 1.96971705331194
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.54741665265078
      - joint_name: panda_joint5
        position: -2.874352034495411
      - joint_name: panda_joint6
        position: 2.670994839666088
      - position: 1.526373839316116
        joint_name: panda_joint7
start_state:
  joint_state:
    position: [-2.824412800654123, -1.7628, 2.364722543676011, -1.166069008364001, -2.213050491453777, 2.271163428911622, 1.127579145831197, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]