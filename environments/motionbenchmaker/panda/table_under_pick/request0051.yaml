num_planning_attempts: 2
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -2.001742855614959
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.336828211709483
      - joint_name: panda_joint3
        position: 1.915159165107617
      - joint_name: panda_joint4
        position: -0.4763870604010711
      - position: -2.628481900228061
        joint_name: panda_joint5
      - position: 3.211784537319001
        joint_name: panda_joint6
      - position: 1.431509306435721
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-1.660347164510779, -1.7628, 2.144477224186627, -1.107072860346003, -2.164509640896727, 2.481201932720185, 1.201719333267555, 0.065, 0.065]
group_name: panda_arm
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood