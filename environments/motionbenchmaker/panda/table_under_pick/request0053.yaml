num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-2.046322742094398, -1.717367121078065, -2.127246619113958, -1.080919577761808, 2.661864730362066, 2.320360175147585, 0.02384662259563773, 0.065, 0.065]
group_name: panda_arm
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.413538385197571
      - position: 1.09254611255586
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.4313310279381377
      - joint_name: panda_joint4
        position: -0.5962185585208789
      - position: -2.544192089158835
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.012605181092013
      - position: -0.1879172100586952
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0