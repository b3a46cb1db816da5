max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.413551033697132
      - position: 1.457081169455575
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -1.603408169630842
      - joint_name: panda_joint4
        position: -1.413600297013918
      - joint_name: panda_joint5
        position: 2.8973
      - joint_name: panda_joint6
        position: 2.805349065207406
      - joint_name: panda_joint7
        position: 2.505086336464589
planner_id: BKPIECEGood
group_name: panda_arm
allowed_planning_time: 60
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0.4774968994676339, 1.7628, 1.072021800629982, -1.583282731335583, 2.513119179351728, 2.205463721087139, -0.160428515007896, 0.065, 0.065]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0