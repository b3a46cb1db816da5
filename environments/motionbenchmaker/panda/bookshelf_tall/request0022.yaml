max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.4402556488674927
      - joint_name: panda_joint2
        position: 1.044747804240103
      - position: 0.223085602080831
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.332467136633294
      - position: -2.720385197451715
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.238588698877325
      - position: 0.3072285006440785
        joint_name: panda_joint7
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
group_name: panda_arm
num_planning_attempts: 2