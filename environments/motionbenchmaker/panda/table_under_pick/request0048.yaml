max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0.4668832744653327, 1.629002682634598, 0.9455975494133545, -1.559020765706338, 2.642786479786474, 2.098474631031964, -0.03786856745015705, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
goal_constraints:
  - joint_constraints:
      - position: 2.286032347424562
        joint_name: panda_joint1
      - position: 1.592263888493746
        joint_name: panda_joint2
      - position: -1.684617595113158
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.470987614650154
      - position: 2.872602609705788
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.778727176409046
      - joint_name: panda_joint7
        position: 2.676868073895815
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
group_name: panda_arm