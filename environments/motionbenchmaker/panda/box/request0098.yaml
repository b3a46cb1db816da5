planner_id: BKPIECEGood
group_name: panda_arm
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
allowed_planning_time: 60
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.215579143385009
        joint_name: panda_joint1
      - position: 1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.1141573027162321
      - joint_name: panda_joint4
        position: -0.9216378069131551
      - position: -0.2401496627847058
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.676971885616891
      - joint_name: panda_joint7
        position: -0.6634326778305993
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]