max_velocity_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: -1.423488236109256
        joint_name: panda_joint1
      - position: 1.636931199636597
        joint_name: panda_joint2
      - position: 1.495379455111517
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.337274800031158
      - position: -1.078558175376052
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.249112756399659
      - position: -2.8973
        joint_name: panda_joint7
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0