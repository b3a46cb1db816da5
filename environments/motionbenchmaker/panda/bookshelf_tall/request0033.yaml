allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -2.203193888097505
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.18025608043984
      - position: -2.52697147942057
        joint_name: panda_joint3
      - position: -1.32821930205493
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.828235244718697
      - position: 2.07715100755158
        joint_name: panda_joint6
      - position: 0.04734271970701585
        joint_name: panda_joint7
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
planner_id: BKPIECEGood
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
group_name: panda_arm
max_velocity_scaling_factor: 0