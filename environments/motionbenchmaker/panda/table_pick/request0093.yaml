start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - position: -2.8973
        joint_name: panda_joint1
      - position: -1.019928306077021
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.323862432452745
      - position: -1.126968421881138
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.890852181712745
      - joint_name: panda_joint6
        position: 2.804068934196231
      - position: 1.226006091059099
        joint_name: panda_joint7
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
group_name: panda_arm
allowed_planning_time: 60
max_velocity_scaling_factor: 0
num_planning_attempts: 2