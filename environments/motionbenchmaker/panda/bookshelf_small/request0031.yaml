num_planning_attempts: 2
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
group_name: panda_arm
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -2.827546802952601
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.5943174091380702
      - position: -2.190036732026754
        joint_name: panda_joint3
      - position: -2.135220268440301
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.803686728878919
      - position: 2.009782857470547
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.1368945215515558
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]