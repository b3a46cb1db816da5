start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0.577555874821976, 1.618474650612017, 0.1803268469364511, -0.814188888030361, -2.896126299012758, 2.228712238577243, 0.4506098935185774, 0.065, 0.065]
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 0.5141702565786798
        joint_name: panda_joint1
      - position: 1.181659937842992
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.23741478762155
      - joint_name: panda_joint4
        position: -0.5744615044572426
      - position: -2.352910331849101
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.821638701341903
      - position: -0.2034245444576787
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
num_planning_attempts: 2