max_velocity_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood
group_name: panda_arm
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-2.694881722723711, -1.7628, -2.225423354705517, -1.221568114069426, 2.422404548262563, 2.274134282065041, 0.1798221931437795, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: -1.517418415128641
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.722343194905131
      - position: 1.230208395778139
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.078442345379644
      - position: -0.0581842364788534
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.706325379991871
      - joint_name: panda_joint7
        position: -0.3628360129252933