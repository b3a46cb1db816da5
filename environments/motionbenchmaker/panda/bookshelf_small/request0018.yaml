workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -2.8973
        joint_name: panda_joint1
      - position: -1.613044620000648
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.010962431135821
      - position: -1.961023838679994
        joint_name: panda_joint4
      - position: 0.8628629881776515
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.736983868521857
      - position: -1.52826000409305
        joint_name: panda_joint7
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
group_name: panda_arm