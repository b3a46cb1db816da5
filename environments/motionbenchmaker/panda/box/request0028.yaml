allowed_planning_time: 60
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: 2.897299632126951
        joint_name: panda_joint1
      - position: -1.70266912059446
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -2.85227060368774
      - position: -1.166650299795662
        joint_name: panda_joint4
      - position: -0.8542965307309669
        joint_name: panda_joint5
      - position: 2.759882647159228
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.3330112890466594
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
group_name: panda_arm