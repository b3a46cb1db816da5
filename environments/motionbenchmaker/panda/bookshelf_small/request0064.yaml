planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
group_name: panda_arm
num_planning_attempts: 2
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
goal_constraints:
  - joint_constraints:
      - position: 0.6559856654881409
        joint_name: panda_joint1
      - position: 1.761327569932803
        joint_name: panda_joint2
      - position: -1.33389030071573
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -2.018615077587734
      - position: 0.4597828422682295
        joint_name: panda_joint5
      - position: 3.749432684858692
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.9993325547078677