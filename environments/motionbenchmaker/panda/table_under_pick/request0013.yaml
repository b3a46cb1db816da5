start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    position: [1.324471895349696, 1.7628, -1.096890600627204, -1.345737471674785, -2.383591222975181, 2.410959217069711, 1.555072185074146, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -2.804416898043743
        joint_name: panda_joint1
      - position: -0.8024640044092112
        joint_name: panda_joint2
      - position: -2.872295203799714
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.021900477480779
      - joint_name: panda_joint5
        position: -2.897285996948265
      - joint_name: panda_joint6
        position: 2.886180489011668
      - joint_name: panda_joint7
        position: 0.3545959823152863
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: panda_arm
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]