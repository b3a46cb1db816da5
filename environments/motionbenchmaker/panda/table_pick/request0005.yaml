max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.081932452687686
      - joint_name: panda_joint2
        position: 0.9852644914386498
      - joint_name: panda_joint3
        position: -0.7121500201073806
      - joint_name: panda_joint4
        position: -1.327180458425294
      - joint_name: panda_joint5
        position: -2.8973
      - position: 2.603729164278595
        joint_name: panda_joint6
      - position: 1.155272383456151
        joint_name: panda_joint7
group_name: panda_arm
allowed_planning_time: 60
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0