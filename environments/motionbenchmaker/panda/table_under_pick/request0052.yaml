group_name: panda_arm
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -2.675059797457493
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.8800932267714624
      - position: 2.276635070094536
        joint_name: panda_joint3
      - position: -1.206619978206996
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.737479478427566
      - position: 2.892919752619187
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.022409660373625
num_planning_attempts: 2
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-1.023115370579445, 1.7628, 1.003541187252084, -1.509661146136575, 2.540691604342341, 2.125967565589251, -0.0975682311689553, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []