num_planning_attempts: 2
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
group_name: panda_arm
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
goal_constraints:
  - joint_constraints:
      - position: 0.8483412858741443
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.568868285631016
      - position: 1.200860804418012
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.432110433880188
      - position: 2.881061328164293
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.236955848944386
      - position: -0.3026324340330279
        joint_name: panda_joint7
planner_id: BKPIECEGood
allowed_planning_time: 60