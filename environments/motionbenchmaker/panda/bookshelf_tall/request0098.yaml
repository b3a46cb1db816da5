workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -2.32926199784257
        joint_name: panda_joint1
      - position: -1.523864278710666
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.338417932088527
      - position: -0.5432650549572832
        joint_name: panda_joint4
      - position: -2.06443994821069
        joint_name: panda_joint5
      - position: 2.81054897134999
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.5825043688145981
planner_id: BKPIECEGood
group_name: panda_arm
allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
num_planning_attempts: 2