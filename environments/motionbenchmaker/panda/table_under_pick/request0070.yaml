workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.06330065428312689
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.026788592864379
      - position: -0.7346069937182431
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.9852037427163
      - position: -2.896831620825474
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.876693874264125
      - position: 1.164475581989564
        joint_name: panda_joint7
group_name: panda_arm
num_planning_attempts: 2
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0.1516600382286243, 1.675009891058192, -0.6920147003968014, -1.005068591647978, -2.393434376946251, 2.331838588819222, 1.033310069585732, 0.065, 0.065]