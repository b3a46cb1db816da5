max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.708247366208874
      - joint_name: panda_joint2
        position: -1.7628
      - joint_name: panda_joint3
        position: -2.671881798768608
      - joint_name: panda_joint4
        position: -0.9992440070406946
      - position: -0.9478348957124229
        joint_name: panda_joint5
      - position: 2.557399667709404
        joint_name: panda_joint6
      - position: -0.561320472721112
        joint_name: panda_joint7
allowed_planning_time: 60
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []