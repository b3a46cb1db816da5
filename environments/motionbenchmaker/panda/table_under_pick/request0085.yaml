max_velocity_scaling_factor: 0
group_name: panda_arm
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0.03963922850974248, 1.7628, 1.082041646588419, -1.546013622226109, 2.502337745206193, 2.24961599439829, -0.1470152440148265, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
allowed_planning_time: 60
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.6620394599116525
      - joint_name: panda_joint2
        position: 0.8074152951868853
      - joint_name: panda_joint3
        position: 0.4217154940736328
      - joint_name: panda_joint4
        position: -1.042315022008848
      - position: -2.89675523303241
        joint_name: panda_joint5
      - position: 2.88256946938643
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.2507290315895384
max_acceleration_scaling_factor: 0