allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [1.307107697677812, 1.565612844656995, -0.7274155799634001, -1.169922008703437, -2.270892258103147, 2.368675112320406, 0.9924072357751265, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
planner_id: BKPIECEGood
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.132305552402944
      - position: 1.223988040826208
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -1.165396639539503
      - position: -0.6944558895270753
        joint_name: panda_joint4
      - position: -2.09396970723537
        joint_name: panda_joint5
      - position: 3.161979639912687
        joint_name: panda_joint6
      - position: 0.7850940635250796
        joint_name: panda_joint7
num_planning_attempts: 2