start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [1.055806402476576, 1.7628, 0.8342276982615328, -1.114549593164312, 2.625863942266626, 2.172215959308546, 0.174553480257308, 0.065, 0.065]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.8028260586637805
      - position: -1.065046981303376
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.073634136331012
      - position: -1.306255973690339
        joint_name: panda_joint4
      - position: -2.8973
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.781957927124641
      - joint_name: panda_joint7
        position: 1.437982552790635
num_planning_attempts: 2
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
allowed_planning_time: 60
group_name: panda_arm
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0