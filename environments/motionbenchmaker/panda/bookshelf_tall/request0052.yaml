group_name: panda_arm
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 2.347354512390062
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.509328783666337
      - position: -2.337546259506035
        joint_name: panda_joint3
      - position: -0.6228518802927918
        joint_name: panda_joint4
      - position: 1.751775088915861
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.718308003211565
      - position: 1.258380487870633
        joint_name: panda_joint7
num_planning_attempts: 2
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
max_velocity_scaling_factor: 0