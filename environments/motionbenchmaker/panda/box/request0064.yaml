max_velocity_scaling_factor: 0
group_name: panda_arm
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.581214599265909
      - joint_name: panda_joint2
        position: -1.7628
      - position: -2.86455674024736
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.8902617121249494
      - joint_name: panda_joint5
        position: -0.5283424999684996
      - position: 2.596283732911665
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.8383368486600478
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood