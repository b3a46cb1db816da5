goal_constraints:
  - joint_constraints:
      - position: -2.449173907330057
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.4348895928118939
      - position: 2.55425159491775
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.22702397359875
      - position: -0.4015449329086083
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.169623897755568
      - joint_name: panda_joint7
        position: -1.710347026074741
num_planning_attempts: 2
max_velocity_scaling_factor: 0
group_name: panda_arm
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
allowed_planning_time: 60
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []