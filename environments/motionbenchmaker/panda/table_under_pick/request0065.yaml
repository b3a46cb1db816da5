workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
allowed_planning_time: 60
group_name: panda_arm
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    position: [-0.06205002273985519, 1.7628, -0.7599506977812481, -1.13844727853351, -2.199177725391151, 2.277008508829268, 1.085736137830989, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_velocity_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.188165591648782
      - joint_name: panda_joint2
        position: 1.290488543154681
      - position: -1.087062809682856
        joint_name: panda_joint3
      - position: -0.8236230665297096
        joint_name: panda_joint4
      - position: -2.352780288652374
        joint_name: panda_joint5
      - position: 2.993678911603929
        joint_name: panda_joint6
      - position: 1.029115351950187
        joint_name: panda_joint7