num_planning_attempts: 2
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
group_name: panda_arm
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: 0.7191252698327487
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.646590742568866
      - joint_name: panda_joint3
        position: 1.369231838457791
      - joint_name: panda_joint4
        position: -0.6140619354790635
      - position: 2.891355155056337
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.710195832803545
      - joint_name: panda_joint7
        position: -0.3830298923669182
allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
max_velocity_scaling_factor: 0