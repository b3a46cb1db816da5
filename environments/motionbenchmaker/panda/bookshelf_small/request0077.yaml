max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: -1.890096715224809
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.09452904069464742
      - position: 2.711676409120256
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.618233219336164
      - position: -0.6888697488788662
        joint_name: panda_joint5
      - position: 3.328183571410063
        joint_name: panda_joint6
      - position: -1.640899329202209
        joint_name: panda_joint7
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
allowed_planning_time: 60