planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -2.778332700195202
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.7589568281648941
      - position: -2.491888262891716
        joint_name: panda_joint3
      - position: -2.135540657583325
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.89729990721644
      - joint_name: panda_joint6
        position: 2.024767106445084
      - position: 0.4576113800781441
        joint_name: panda_joint7
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0