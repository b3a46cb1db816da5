planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.982028476069622
      - position: 1.7628
        joint_name: panda_joint2
      - position: 1.39649562671062
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.938527506921381
      - position: 2.799299040102768
        joint_name: panda_joint5
      - position: 2.358246372038305
        joint_name: panda_joint6
      - position: -0.6441257786840742
        joint_name: panda_joint7
num_planning_attempts: 2
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
allowed_planning_time: 60
group_name: panda_arm
max_acceleration_scaling_factor: 0