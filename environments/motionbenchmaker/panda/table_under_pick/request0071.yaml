allowed_planning_time: 60
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.02996950529917277
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.16379390476238
      - position: -1.175200385384268
        joint_name: panda_joint3
      - position: -0.9700812775713551
        joint_name: panda_joint4
      - position: -2.897299705002829
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.048196344346275
      - joint_name: panda_joint7
        position: 1.554139618538963
group_name: panda_arm
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [1.906876284377609, -1.7628, -2.139288109188289, -1.114581917234288, 2.672627195035642, 2.225180886685697, -0.003452154090452509, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
planner_id: BKPIECEGood
num_planning_attempts: 2