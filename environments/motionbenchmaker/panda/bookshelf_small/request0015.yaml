start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
goal_constraints:
  - joint_constraints:
      - position: 2.204023774811294
        joint_name: panda_joint1
      - position: -1.15762774464668
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -1.872038707054215
      - position: -1.331512653046639
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.862529651810114
      - joint_name: panda_joint6
        position: 2.896988129163763
      - joint_name: panda_joint7
        position: -0.01361690648963164
group_name: panda_arm
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60