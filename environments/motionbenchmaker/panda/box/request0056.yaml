num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.456892037684698
      - joint_name: panda_joint2
        position: -1.727895494130767
      - position: 2.656500952035208
        joint_name: panda_joint3
      - position: -1.165357777561226
        joint_name: panda_joint4
      - position: 1.144064408691521
        joint_name: panda_joint5
      - position: 2.608928056871545
        joint_name: panda_joint6
      - position: -1.096206849201749
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
allowed_planning_time: 60
max_velocity_scaling_factor: 0
group_name: panda_arm
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0