group_name: panda_arm
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.7883882410086964
      - position: 1.7628
        joint_name: panda_joint2
      - position: 0.1956422387935928
        joint_name: panda_joint3
      - position: -1.12862898211836
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -0.6522002012016479
      - joint_name: panda_joint6
        position: 2.831054138921619
      - position: -0.344218686201979
        joint_name: panda_joint7
allowed_planning_time: 60
num_planning_attempts: 2
planner_id: BKPIECEGood