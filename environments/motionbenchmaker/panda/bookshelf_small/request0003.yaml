start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.03109434502181958
      - joint_name: panda_joint2
        position: 1.455622623776775
      - position: -1.540378258747634
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.325739289661995
      - joint_name: panda_joint5
        position: 2.89729957557259
      - position: 3.118078999723432
        joint_name: panda_joint6
      - position: 2.486272457388891
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
group_name: panda_arm