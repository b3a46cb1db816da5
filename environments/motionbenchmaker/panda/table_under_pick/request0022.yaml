max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.1389428037301675
      - position: 0.6239976656103038
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.07636495850167466
      - joint_name: panda_joint4
        position: -1.271766861034966
      - position: -2.897247339990321
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.804973214631464
      - position: 0.5087268940774385
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    position: [-0.7469227915783899, 1.7628, 1.085096397024535, -1.520709853276019, 2.487789392507212, 2.27106816004005, -0.1240505784413294, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
group_name: panda_arm
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
allowed_planning_time: 60