goal_constraints:
  - joint_constraints:
      - position: -0.774162958549217
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.077120834313288
      - position: -1.021784972462202
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.053746604825871
      - position: -2.71867698066864
        joint_name: panda_joint5
      - position: 2.958158422734459
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.224369474622416
num_planning_attempts: 2
group_name: panda_arm
allowed_planning_time: 60
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [-0.766088232400347, 1.7628, -0.9376394704652101, -0.9550733564234544, -2.062404909737516, 2.498491328616494, 1.005824748884787, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_acceleration_scaling_factor: 0