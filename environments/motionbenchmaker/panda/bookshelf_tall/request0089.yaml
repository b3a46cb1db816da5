allowed_planning_time: 60
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
max_velocity_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: -1.682232346687582
        joint_name: panda_joint1
      - position: -1.38238163003715
        joint_name: panda_joint2
      - position: 1.577522594752756
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.253141351180346
      - joint_name: panda_joint5
        position: 2.877705065865769
      - position: 2.54665102550048
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 2.44785693496767
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]