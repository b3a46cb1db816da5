start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    position: [-1.079043240843149, -1.579578269372837, 2.448362188615739, -1.147780527576163, -2.327148549615938, 2.335410004949415, 1.004908632150733, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
num_planning_attempts: 2
group_name: panda_arm
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -1.039442517561418
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.064377073969384
      - position: 2.139682860506699
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.013412960897372
      - joint_name: panda_joint5
        position: -2.484430176732048
      - position: 2.994932992203713
        joint_name: panda_joint6
      - position: 0.9660303059779628
        joint_name: panda_joint7
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
max_velocity_scaling_factor: 0