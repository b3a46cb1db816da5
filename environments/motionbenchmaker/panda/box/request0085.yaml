allowed_planning_time: 60
group_name: panda_arm
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: 2.088244327829652
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.7628
      - joint_name: panda_joint3
        position: -2.656775998866487
      - joint_name: panda_joint4
        position: -1.095922050462597
      - position: -1.108694543409788
        joint_name: panda_joint5
      - position: 2.603447842793551
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.5417214690456545
num_planning_attempts: 2