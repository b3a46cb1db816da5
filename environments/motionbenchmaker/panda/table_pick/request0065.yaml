group_name: panda_arm
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
num_planning_attempts: 2
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -1.376149377009922
        joint_name: panda_joint1
      - position: 1.219565830926679
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.4691147798664053
      - position: -0.6089607716672742
        joint_name: panda_joint4
      - position: -2.740936651205615
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.846931444619247
      - joint_name: panda_joint7
        position: -0.03959624911059179