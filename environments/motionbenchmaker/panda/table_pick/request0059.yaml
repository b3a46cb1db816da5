max_velocity_scaling_factor: 0
group_name: panda_arm
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
allowed_planning_time: 60
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.7750028818478482
      - joint_name: panda_joint2
        position: 1.369573970510895
      - joint_name: panda_joint3
        position: -1.152338553500585
      - position: -0.4784875016460948
        joint_name: panda_joint4
      - position: -1.284383941437015
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.133273938925092
      - position: 0.04083142208169776
        joint_name: panda_joint7
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]