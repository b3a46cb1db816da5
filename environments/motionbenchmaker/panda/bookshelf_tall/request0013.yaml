max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -1.172574174492752
        joint_name: panda_joint1
      - position: 0.649392527117319
        joint_name: panda_joint2
      - position: -0.02185455937982063
        joint_name: panda_joint3
      - position: -0.863193958471728
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 0.1032787201361327
      - position: 3.085281636448727
        joint_name: panda_joint6
      - position: -2.449094219459021
        joint_name: panda_joint7
planner_id: BKPIECEGood
allowed_planning_time: 60
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: panda_arm