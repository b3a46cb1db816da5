goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.183144907252012
      - position: -0.898144070267848
        joint_name: panda_joint2
      - position: -1.243864654021232
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -2.271888129863386
      - joint_name: panda_joint5
        position: 0.2124815770830972
      - position: 3.568959200416441
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 2.897299890837156
group_name: panda_arm
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60
planner_id: BKPIECEGood