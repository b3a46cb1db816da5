max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.400334841184391
        joint_name: panda_joint1
      - position: -1.65463921554146
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -1.882462082582143
      - joint_name: panda_joint4
        position: -0.4438146124522435
      - joint_name: panda_joint5
        position: 2.677278689365639
      - joint_name: panda_joint6
        position: 2.819699809153233
      - position: -0.05012154609793111
        joint_name: panda_joint7
planner_id: BKPIECEGood
allowed_planning_time: 60
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]