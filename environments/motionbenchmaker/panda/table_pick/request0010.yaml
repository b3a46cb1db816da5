max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
num_planning_attempts: 2
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.128522041809744
      - joint_name: panda_joint2
        position: -1.003043718240767
      - position: 1.938091408360989
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.369661502317688
      - joint_name: panda_joint5
        position: -2.89726023098121
      - joint_name: panda_joint6
        position: 2.892441401317922
      - position: 1.459308692551188
        joint_name: panda_joint7
planner_id: BKPIECEGood
group_name: panda_arm
allowed_planning_time: 60