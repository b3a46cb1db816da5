allowed_planning_time: 60
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -0.887769096251653
        joint_name: panda_joint1
      - position: 1.111189425030478
        joint_name: panda_joint2
      - position: -0.1225434452965311
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.562012828604319
      - joint_name: panda_joint5
        position: -2.384890512292601
      - position: 3.013772824863876
        joint_name: panda_joint6
      - position: 0.1439331066588388
        joint_name: panda_joint7
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
start_state:
  joint_state:
    position: [1.711414667303551, -1.643774506002506, -2.320115317639666, -1.171316816969668, 2.744180168827884, 2.187210356371422, 0.1442364426768286, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
num_planning_attempts: 2
group_name: panda_arm