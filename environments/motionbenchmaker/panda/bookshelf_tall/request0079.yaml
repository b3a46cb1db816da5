workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.08949931291765688
      - joint_name: panda_joint2
        position: 1.185430407841462
      - joint_name: panda_joint3
        position: -1.257883818175065
      - joint_name: panda_joint4
        position: -1.058657969574787
      - joint_name: panda_joint5
        position: 2.782230913681305
      - joint_name: panda_joint6
        position: 2.708505940309851
      - joint_name: panda_joint7
        position: 2.21016542131304
max_velocity_scaling_factor: 0
allowed_planning_time: 60
group_name: panda_arm
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
num_planning_attempts: 2