max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
max_velocity_scaling_factor: 0
num_planning_attempts: 2
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: -1.896228792752421
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.7628
      - joint_name: panda_joint3
        position: 1.833022060960537
      - joint_name: panda_joint4
        position: -1.797488886006734
      - joint_name: panda_joint5
        position: -2.694891650746822
      - position: 2.333007108020731
        joint_name: panda_joint6
      - position: 2.081869128406381
        joint_name: panda_joint7
allowed_planning_time: 60
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]