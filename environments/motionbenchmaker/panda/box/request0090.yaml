num_planning_attempts: 2
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
group_name: panda_arm
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: -0.7440348346658716
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.7628
      - joint_name: panda_joint3
        position: 0.277463902517031
      - position: -1.188693986639102
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -1.014543124571912
      - position: 2.818686774290199
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.1714061490626704
allowed_planning_time: 60