planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.032282891844585
      - position: 1.059573911241771
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.5205312443623512
      - joint_name: panda_joint4
        position: -1.48444074873564
      - position: -2.798627262394843
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.067011920355786
      - joint_name: panda_joint7
        position: 0.1436214379397018
group_name: panda_arm
num_planning_attempts: 2
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
allowed_planning_time: 60