planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [-1.293422088382836, -1.7628, 2.192399930208207, -1.401911351727197, -2.228307210609483, 2.339730607650385, 1.379583788430917, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
group_name: panda_arm
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.320756781578352
      - joint_name: panda_joint2
        position: -0.963092514798785
      - joint_name: panda_joint3
        position: 2.0596928033998
      - position: -1.439902239096061
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.897298976767258
      - position: 2.759979507570755
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.371851339113282