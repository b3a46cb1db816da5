planner_id: BKPIECEGood
num_planning_attempts: 2
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.424607336201378
      - joint_name: panda_joint2
        position: -0.9291280010261126
      - joint_name: panda_joint3
        position: 2.125732559524379
      - joint_name: panda_joint4
        position: -1.554446791279495
      - position: -2.888591637972599
        joint_name: panda_joint5
      - position: 2.643200184146991
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.322021330100089
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""