planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-1.399868176635142, -1.7628, 2.393671766434024, -1.053456271353747, -2.197038408503373, 2.308626478100429, 1.026886381480709, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
group_name: panda_arm
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - position: -1.566009252957514
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.308033451900765
      - joint_name: panda_joint3
        position: 2.068663205713421
      - position: -0.7158287480777074
        joint_name: panda_joint4
      - position: -2.288624200098908
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.034522204170364
      - position: 0.9550458352024296
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2