allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.462511289796763
      - position: 1.371636564231999
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.6589482259249602
      - joint_name: panda_joint4
        position: -0.9392297925843232
      - joint_name: panda_joint5
        position: -2.897123264715585
      - joint_name: panda_joint6
        position: 2.295784124349354
      - position: -0.03824705371078051
        joint_name: panda_joint7
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: panda_arm
max_acceleration_scaling_factor: 0