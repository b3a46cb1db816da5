start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_velocity_scaling_factor: 0
allowed_planning_time: 60
group_name: panda_arm
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.5763788262678665
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.034842339032081
      - joint_name: panda_joint3
        position: -0.733002607588305
      - joint_name: panda_joint4
        position: -1.072599197717355
      - joint_name: panda_joint5
        position: -2.560099667646372
      - position: 2.817811504150615
        joint_name: panda_joint6
      - position: 0.8545647650651139
        joint_name: panda_joint7
num_planning_attempts: 2
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]