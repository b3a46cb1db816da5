max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.037315339931069
      - position: 1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.138121265124214
      - joint_name: panda_joint4
        position: -1.061980963271481
      - joint_name: panda_joint5
        position: 0.4277974592208902
      - joint_name: panda_joint6
        position: 2.804111151783916
      - joint_name: panda_joint7
        position: -0.8732791737053157
allowed_planning_time: 60
num_planning_attempts: 2
group_name: panda_arm
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
planner_id: BKPIECEGood