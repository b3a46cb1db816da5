start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
max_velocity_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 0.2198236487959681
        joint_name: panda_joint1
      - position: 1.7628
        joint_name: panda_joint2
      - position: 0.493968149708335
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.096757808647285
      - position: -1.108880066454896
        joint_name: panda_joint5
      - position: 2.603100275650879
        joint_name: panda_joint6
      - position: -0.06271751532430872
        joint_name: panda_joint7
group_name: panda_arm
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0