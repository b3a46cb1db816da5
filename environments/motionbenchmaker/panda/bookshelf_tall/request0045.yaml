workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
allowed_planning_time: 60
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.3126409216443818
      - position: 1.053714975436658
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.8377096861493419
      - joint_name: panda_joint4
        position: -1.814486735629625
      - joint_name: panda_joint5
        position: -2.8973
      - joint_name: panda_joint6
        position: 2.188345688717592
      - joint_name: panda_joint7
        position: 1.370065348145492