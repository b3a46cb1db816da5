goal_constraints:
  - joint_constraints:
      - position: -2.171980937569683
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.155587941566952
      - joint_name: panda_joint3
        position: 1.895787532307946
      - joint_name: panda_joint4
        position: -1.489459356579944
      - joint_name: panda_joint5
        position: -2.88481071902569
      - joint_name: panda_joint6
        position: 2.749473960812636
      - joint_name: panda_joint7
        position: 1.605836757664792
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    position: [-2.350365528762955, -1.7628, 2.280671077192007, -1.181284940389385, -2.140717844538105, 2.35793561715724, 1.137062985653922, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
group_name: panda_arm
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60