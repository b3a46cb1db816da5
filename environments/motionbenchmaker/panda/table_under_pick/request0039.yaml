group_name: panda_arm
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [1.524959962420038, -1.7628, -2.308096843137051, -1.086138832362168, 2.484770870923847, 2.258243545604118, 0.2740594223339225, 0.065, 0.065]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.581736408418513
      - position: 1.717333507168185
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.803727737277604
      - joint_name: panda_joint4
        position: -1.127154093377952
      - position: -0.02148949293163512
        joint_name: panda_joint5
      - position: 3.738290015049096
        joint_name: panda_joint6
      - position: 2.103426453664524
        joint_name: panda_joint7
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
allowed_planning_time: 60