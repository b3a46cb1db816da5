planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.8135752018134265
      - joint_name: panda_joint2
        position: -1.326895004490703
      - joint_name: panda_joint3
        position: -1.556320974021565
      - position: -1.598051758916318
        joint_name: panda_joint4
      - position: -2.889309876267331
        joint_name: panda_joint5
      - position: 2.568157545826932
        joint_name: panda_joint6
      - position: -0.7925757090812523
        joint_name: panda_joint7
allowed_planning_time: 60
num_planning_attempts: 2
group_name: panda_arm