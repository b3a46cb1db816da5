planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.276968245819428
      - position: 1.750390221050467
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.001591922477048115
      - joint_name: panda_joint4
        position: -1.129429087426878
      - position: 0.001495387115224801
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.874859156483685
      - position: -0.9430318304984272
        joint_name: panda_joint7
group_name: panda_arm
max_velocity_scaling_factor: 0
num_planning_attempts: 2