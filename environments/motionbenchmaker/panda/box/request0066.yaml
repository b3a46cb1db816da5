workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.7530693196891
      - joint_name: panda_joint2
        position: -1.7628
      - joint_name: panda_joint3
        position: -2.810021251287942
      - position: -0.9087002911555482
        joint_name: panda_joint4
      - position: -0.6538020955411145
        joint_name: panda_joint5
      - position: 2.576854819436935
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.4148040349502674
group_name: panda_arm
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_velocity_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2