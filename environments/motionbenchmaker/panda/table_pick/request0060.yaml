max_acceleration_scaling_factor: 0
num_planning_attempts: 2
group_name: panda_arm
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -0.011566120199689
        joint_name: panda_joint1
      - position: 1.761828126013178
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -2.043146265357743
      - position: -1.179462940009956
        joint_name: panda_joint4
      - position: -0.1926085620634186
        joint_name: panda_joint5
      - position: 3.736314296631971
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.1260329159196593
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]