max_acceleration_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.07835955132661335
      - position: 1.102274624614058
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.879318737904293
      - joint_name: panda_joint4
        position: -1.955401450085346
      - joint_name: panda_joint5
        position: 2.897299581440256
      - joint_name: panda_joint6
        position: 1.614526293571584
      - position: 1.579796926331053
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
group_name: panda_arm