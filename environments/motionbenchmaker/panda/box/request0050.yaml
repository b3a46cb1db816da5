workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
group_name: panda_arm
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.014741202400288
      - joint_name: panda_joint2
        position: 1.7628
      - position: 0.4215556729774307
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.186699978600545
      - position: -1.181335868997791
        joint_name: panda_joint5
      - position: 2.688793919668749
        joint_name: panda_joint6
      - position: -0.2183092695054311
        joint_name: panda_joint7
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
max_velocity_scaling_factor: 0