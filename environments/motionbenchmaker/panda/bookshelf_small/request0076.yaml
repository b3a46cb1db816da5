max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.892078774427572
      - joint_name: panda_joint2
        position: 1.7628
      - joint_name: panda_joint3
        position: 1.183399829638198
      - joint_name: panda_joint4
        position: -2.050866826856804
      - position: 2.683232278476329
        joint_name: panda_joint5
      - position: 1.949195409731622
        joint_name: panda_joint6
      - position: -0.515481046996274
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
group_name: panda_arm
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""