num_planning_attempts: 2
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
group_name: panda_arm
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -1.301533653859414
        joint_name: panda_joint1
      - position: -1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.219356686575876
      - joint_name: panda_joint4
        position: -2.073996310478707
      - joint_name: panda_joint5
        position: 2.894171362710726
      - position: 2.096191227960891
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 2.83411115550008
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]