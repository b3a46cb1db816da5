max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.3642155966063669
        joint_name: panda_joint1
      - position: 1.426438818259459
        joint_name: panda_joint2
      - position: -1.898782064225361
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.04277618327782673
      - position: -1.791996074736754
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.328456016727361
      - joint_name: panda_joint7
        position: 1.319386206654911
num_planning_attempts: 2
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [2.137633914213135, -1.641756633548923, -2.343675563220585, -1.172360708287675, 2.634932765874932, 2.23285937444433, 0.234316505851879, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60
planner_id: BKPIECEGood
group_name: panda_arm