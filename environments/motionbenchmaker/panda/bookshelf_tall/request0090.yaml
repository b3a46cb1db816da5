max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
group_name: panda_arm
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -2.464414265657454
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.8057988538432715
      - joint_name: panda_joint3
        position: 1.560979231844785
      - position: -1.253855398088366
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.030696002691047
      - position: 2.593306802612959
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 2.785257000657623
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]