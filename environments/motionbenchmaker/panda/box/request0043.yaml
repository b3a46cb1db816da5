start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.7991409745885278
      - joint_name: panda_joint2
        position: 1.628206875921527
      - position: 0.1030041532665393
        joint_name: panda_joint3
      - position: -1.193363042828717
        joint_name: panda_joint4
      - position: -0.3072949321389897
        joint_name: panda_joint5
      - position: 2.803557302449027
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.6515312363513148
max_velocity_scaling_factor: 0
group_name: panda_arm