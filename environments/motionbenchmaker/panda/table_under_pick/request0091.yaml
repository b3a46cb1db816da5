allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-0.2826286104508795, 1.7628, -0.97627147208457, -1.009042051142053, -2.464319974658905, 2.39459480211461, 1.368175730233417, 0.065, 0.065]
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.773475403905178
      - position: -1.283734654734753
        joint_name: panda_joint2
      - position: -1.94800766314422
        joint_name: panda_joint3
      - position: -1.211591114805961
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 0.06628056935679021
      - position: 3.75127264244071
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 2.770005708667868
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
group_name: panda_arm
max_velocity_scaling_factor: 0