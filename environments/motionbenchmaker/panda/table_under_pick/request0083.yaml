num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0.9482434199918401, 1.7628, 1.038207431443166, -1.461072255822938, 2.647122473092531, 2.071844160623058, -0.1576905502305331, 0.065, 0.065]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.6574168172303119
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.8504942450876775
      - position: 2.13581463070478
        joint_name: panda_joint3
      - position: -1.322440909840107
        joint_name: panda_joint4
      - position: -2.614181062058866
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.905366422569434
      - joint_name: panda_joint7
        position: 0.9662301095911866
group_name: panda_arm