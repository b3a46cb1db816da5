max_velocity_scaling_factor: 0
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
group_name: panda_arm
allowed_planning_time: 60
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
goal_constraints:
  - joint_constraints:
      - position: -0.8875439738393675
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.9862201600629567
      - position: 1.55484432806347
        joint_name: panda_joint3
      - position: -1.977744878768406
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.812079616581489
      - position: 2.291914443220646
        joint_name: panda_joint6
      - position: -0.4711546243474894
        joint_name: panda_joint7