num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.8059750525098157
      - joint_name: panda_joint2
        position: 1.375234400978514
      - position: -1.382873943669727
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.8166438966831037
      - position: 2.8973
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.153247195530318
      - position: 2.328925322973433
        joint_name: panda_joint7
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0.9311895986814283, 1.545821657941594, -0.8547951975362738, -1.363247672449117, -2.287437641709186, 2.384804949805142, 1.168946355858707, 0.065, 0.065]
group_name: panda_arm