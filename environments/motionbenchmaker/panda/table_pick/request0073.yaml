num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.7805803231532505
      - position: 1.414461588286314
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -1.002599224963341
      - joint_name: panda_joint4
        position: -0.3546033505745243
      - joint_name: panda_joint5
        position: -1.90683974047405
      - joint_name: panda_joint6
        position: 3.101634892858767
      - position: 0.53685602219884
        joint_name: panda_joint7
allowed_planning_time: 60
group_name: panda_arm
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0