group_name: panda_arm
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.002118100083415674
      - joint_name: panda_joint2
        position: 1.7628
      - position: 0.4525017385126204
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.033764812075814
      - position: -0.9858443320093055
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.605412914703017
      - joint_name: panda_joint7
        position: -0.2750716163050196
allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0