max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.6339719581713803
        joint_name: panda_joint1
      - position: 1.715578891822489
        joint_name: panda_joint2
      - position: 2.090377193685252
        joint_name: panda_joint3
      - position: -0.9031071701501385
        joint_name: panda_joint4
      - position: 0.08484450193030887
        joint_name: panda_joint5
      - position: 3.681347864565646
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.749919355033754
group_name: panda_arm
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
num_planning_attempts: 2
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]