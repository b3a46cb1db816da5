start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0.6402724198887454, 1.7628, 0.9205141503878055, -1.123227777835835, 2.470987562669364, 2.299560721706325, 0.1912066818152984, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
group_name: panda_arm
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.830167950121806
      - joint_name: panda_joint2
        position: -1.295477747618089
      - position: 2.809117614084081
        joint_name: panda_joint3
      - position: -0.2592158334913143
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.787749972017725
      - joint_name: panda_joint6
        position: 3.173023191819905
      - joint_name: panda_joint7
        position: 0.7523866130607674