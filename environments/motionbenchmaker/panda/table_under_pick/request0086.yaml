group_name: panda_arm
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.1844923020415932
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.9775592000979355
      - joint_name: panda_joint3
        position: -1.173717042711425
      - joint_name: panda_joint4
        position: -1.289200605806079
      - position: -2.897190761077234
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.952627932438874
      - joint_name: panda_joint7
        position: 1.417873935880509
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-0.0787658195292258, 1.7628, -1.126051176122215, -1.346774929531899, -2.083212353768706, 2.586577627527237, 1.329960805223898, 0.065, 0.065]