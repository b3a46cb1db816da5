start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
num_planning_attempts: 2
planner_id: BKPIECEGood
group_name: panda_arm
allowed_planning_time: 60
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.492819781793099
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.7488285542524749
      - position: -1.222950507424059
        joint_name: panda_joint3
      - position: -0.991558073741958
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 1.784264406745764
      - position: 2.728351004948311
        joint_name: panda_joint6
      - position: 2.886563700698918
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0