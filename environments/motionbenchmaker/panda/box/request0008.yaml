max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
group_name: panda_arm
num_planning_attempts: 2
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.163118940597262
      - joint_name: panda_joint2
        position: 1.7628
      - joint_name: panda_joint3
        position: 0.1634780963253273
      - position: -1.007037091420395
        joint_name: panda_joint4
      - position: -0.429635599512583
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.75251489706076
      - position: -0.5598538492589292
        joint_name: panda_joint7
allowed_planning_time: 60