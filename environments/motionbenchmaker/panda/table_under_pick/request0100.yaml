allowed_planning_time: 60
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - position: -0.3792612142631315
        joint_name: panda_joint1
      - position: 1.082516865941457
        joint_name: panda_joint2
      - position: -0.9476682813897659
        joint_name: panda_joint3
      - position: -1.093136453709262
        joint_name: panda_joint4
      - position: -2.594500643829332
        joint_name: panda_joint5
      - position: 2.885954178223385
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.062676596537524
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-0.4934386004639377, 1.734646749629779, -0.6367874110200166, -0.8535782805952635, -2.203026646917727, 2.35911084736389, 0.8097216639572152, 0.065, 0.065]
group_name: panda_arm
max_velocity_scaling_factor: 0
num_planning_attempts: 2