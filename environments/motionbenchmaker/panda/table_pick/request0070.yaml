goal_constraints:
  - joint_constraints:
      - position: 1.213391996155202
        joint_name: panda_joint1
      - position: 1.101922943434969
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.6521591266193065
      - position: -0.7394218193006881
        joint_name: panda_joint4
      - position: -2.650626367370196
        joint_name: panda_joint5
      - position: 2.847684322060854
        joint_name: panda_joint6
      - position: -0.2632549495002729
        joint_name: panda_joint7
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
group_name: panda_arm
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]