max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.82641905801012
        joint_name: panda_joint1
      - position: 1.150905630985404
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.9254118255066165
      - joint_name: panda_joint4
        position: -1.207111462590091
      - position: -2.8973
        joint_name: panda_joint5
      - position: 2.681592711695175
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.392271002124859
num_planning_attempts: 2
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
group_name: panda_arm
allowed_planning_time: 60
planner_id: BKPIECEGood