workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
group_name: panda_arm
planner_id: BKPIECEGood
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.5066389800961051
      - position: 1.324161564790217
        joint_name: panda_joint2
      - position: -1.083391927723145
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.8914700323440444
      - joint_name: panda_joint5
        position: -2.599018613448374
      - position: 2.907934716423505
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.295291579491028
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
max_acceleration_scaling_factor: 0
allowed_planning_time: 60