workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -1.975785772204715
        joint_name: panda_joint1
      - position: -1.16308910615557
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.641933352838693
      - joint_name: panda_joint4
        position: -1.257498298782517
      - joint_name: panda_joint5
        position: 2.711235094879315
      - joint_name: panda_joint6
        position: 2.108815130069702
      - position: 1.505097898752014
        joint_name: panda_joint7
group_name: panda_arm
planner_id: BKPIECEGood
num_planning_attempts: 2
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
max_acceleration_scaling_factor: 0
allowed_planning_time: 60