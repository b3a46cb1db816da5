max_velocity_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.8973
      - joint_name: panda_joint2
        position: -1.195675181460938
      - joint_name: panda_joint3
        position: 2.184839531830943
      - position: -2.135977425039274
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.223772793508837
      - joint_name: panda_joint6
        position: 2.319425603185663
      - joint_name: panda_joint7
        position: 1.251390396766141
group_name: panda_arm
num_planning_attempts: 2