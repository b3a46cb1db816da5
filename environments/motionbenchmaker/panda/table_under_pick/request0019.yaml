goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.002520783801871
      - joint_name: panda_joint2
        position: 1.069117168355634
      - position: -1.068849300360168
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.427858024976397
      - position: -2.852595018518868
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.699080696377276
      - position: 1.410965009721028
        joint_name: panda_joint7
group_name: panda_arm
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0.753848226903771, 1.7628, -0.7264737385353404, -1.050152920278182, -2.320924962951603, 2.268519037975376, 1.090186613493809, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0