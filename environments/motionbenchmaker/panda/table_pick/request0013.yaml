num_planning_attempts: 2
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.196168600113979
      - joint_name: panda_joint2
        position: 1.190926789696705
      - joint_name: panda_joint3
        position: -0.8978841061644334
      - position: -0.9742188248583624
        joint_name: panda_joint4
      - position: -2.709626458428917
        joint_name: panda_joint5
      - position: 2.841949646404625
        joint_name: panda_joint6
      - position: 1.195642598856105
        joint_name: panda_joint7
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: panda_arm