workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
group_name: panda_arm
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-1.636244202231122, -1.727600721805261, 2.151882512684261, -1.067929829563418, -2.212826056288722, 2.499661485638955, 1.192767008980955, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.9396667038985
      - joint_name: panda_joint2
        position: -0.8420276753930837
      - joint_name: panda_joint3
        position: 2.559871495749173
      - position: -1.095322295136651
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.894803007567159
      - position: 2.886324616005942
        joint_name: panda_joint6
      - position: 0.9733898862757646
        joint_name: panda_joint7
allowed_planning_time: 60
max_velocity_scaling_factor: 0