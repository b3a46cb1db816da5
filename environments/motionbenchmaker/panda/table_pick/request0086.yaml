max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 1.927081583999499
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.692972837935693
      - position: -1.708058958104131
        joint_name: panda_joint3
      - position: -1.132794952872321
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.897266425930345
      - position: 2.95669237847703
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 2.778358211207785
start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60
group_name: panda_arm
planner_id: BKPIECEGood