planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.1989122828770327
      - position: 1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.2743571523017601
      - position: -1.086916393937467
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -0.7854602184218554
      - joint_name: panda_joint6
        position: 2.75277176929227
      - position: -0.215881792931107
        joint_name: panda_joint7
group_name: panda_arm
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]