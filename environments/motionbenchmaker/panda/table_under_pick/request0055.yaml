num_planning_attempts: 2
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-0.8383455267525841, 1.679447630212912, -0.9369446803638297, -1.118106783626326, -2.376754236827236, 2.433842757220529, 1.27505121932834, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
max_velocity_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.339254987807985
      - position: 0.9180840984706248
        joint_name: panda_joint2
      - position: -0.2754352038427541
        joint_name: panda_joint3
      - position: -0.8437860304465924
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.89710959421054
      - joint_name: panda_joint6
        position: 2.974681819812566
      - position: 0.7661586907765062
        joint_name: panda_joint7