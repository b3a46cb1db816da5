goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.587629526696522
      - position: 1.204479563363537
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.435655107571364
      - position: -1.088794423824943
        joint_name: panda_joint4
      - position: -2.041656471669176
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.439706689854514
      - position: 0.3084466273395371
        joint_name: panda_joint7
planner_id: BKPIECEGood
group_name: panda_arm
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_velocity_scaling_factor: 0