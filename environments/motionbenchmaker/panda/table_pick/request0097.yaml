group_name: panda_arm
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.450647635904829
        joint_name: panda_joint1
      - position: 1.078938644440302
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.5970645066965297
      - joint_name: panda_joint4
        position: -0.9216871402614532
      - joint_name: panda_joint5
        position: -2.8973
      - position: 2.82844411959694
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.072566754599006
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []