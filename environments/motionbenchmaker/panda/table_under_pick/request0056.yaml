planner_id: BKPIECEGood
group_name: panda_arm
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 2.123014580432838
        joint_name: panda_joint1
      - position: -0.7562456487151105
        joint_name: panda_joint2
      - position: 2.551644169413399
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.144795738958549
      - joint_name: panda_joint5
        position: -2.896925118841612
      - joint_name: panda_joint6
        position: 2.915069181317957
      - joint_name: panda_joint7
        position: 0.9416615342645895
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
start_state:
  joint_state:
    position: [2.474105296134502, -1.589627330300388, 2.209615995681331, -1.22757934205933, -2.293883666574652, 2.473144558800157, 1.191424029618725, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]