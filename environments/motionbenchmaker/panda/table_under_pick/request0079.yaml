allowed_planning_time: 60
num_planning_attempts: 2
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.7179023928309805
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.165639857618016
      - position: -1.118043870625622
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.9144241490012895
      - position: 2.875420622315406
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.911398123281494
      - position: 2.02119997779503
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    position: [-0.5131131932545965, 1.592829104023911, 0.914822355941422, -1.357052035840925, 2.62492937786623, 2.248883449748663, 0.09567992052053606, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
group_name: panda_arm