max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.668584942220711
      - joint_name: panda_joint2
        position: -0.578159885355867
      - position: 2.127510347478277
        joint_name: panda_joint3
      - position: -0.6759818426641278
        joint_name: panda_joint4
      - position: -2.892333956088005
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.659205753946776
      - position: 1.055403898748483
        joint_name: panda_joint7
group_name: panda_arm
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
num_planning_attempts: 2