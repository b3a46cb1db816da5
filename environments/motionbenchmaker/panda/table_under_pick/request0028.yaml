max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [-2.366077220719151, -1.677895233222899, 2.542917621534948, -0.9901042639425963, -2.307375691417056, 2.294847594862865, 0.8946406770718495, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
planner_id: BKPIECEGood
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.255040550745567
      - joint_name: panda_joint2
        position: -1.029982743100682
      - joint_name: panda_joint3
        position: 2.249809746760351
      - joint_name: panda_joint4
        position: -1.155628980721567
      - joint_name: panda_joint5
        position: -2.588250211737981
      - joint_name: panda_joint6
        position: 2.845648683736442
      - joint_name: panda_joint7
        position: 0.9968136127347241
allowed_planning_time: 60
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""