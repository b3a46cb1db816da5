allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
num_planning_attempts: 2
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -1.388779771038506
        joint_name: panda_joint1
      - position: 0.7840215566514918
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.05694016515331011
      - position: -1.393653318175432
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 0.1686729816987118
      - joint_name: panda_joint6
        position: 3.73800394405906
      - joint_name: panda_joint7
        position: -2.455440554927777
group_name: panda_arm
max_acceleration_scaling_factor: 0