max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.1141324414776869
      - joint_name: panda_joint2
        position: 1.324121752191375
      - position: 0.6013464287858004
        joint_name: panda_joint3
      - position: -0.4363774940874957
        joint_name: panda_joint4
      - position: -2.608345092573337
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.881903054615163
      - position: -0.31709308841215
        joint_name: panda_joint7
planner_id: BKPIECEGood
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0.3135073305940722, 1.70416859644191, -0.3631149323160493, -0.7230014150166278, -2.512597608097201, 2.346660107962084, 0.7153993794260678, 0.065, 0.065]