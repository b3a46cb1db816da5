workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 2.854805758970185
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.761074319445285
      - joint_name: panda_joint3
        position: 2.746073104381355
      - joint_name: panda_joint4
        position: -1.302349284848668
      - position: -2.886483053077733
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.704825856658807
      - joint_name: panda_joint7
        position: 0.8269278181292251
allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
num_planning_attempts: 2
group_name: panda_arm