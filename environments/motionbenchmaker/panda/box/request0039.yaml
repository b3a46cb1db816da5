max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: panda_arm
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.02354096268204155
      - position: 1.593259510183035
        joint_name: panda_joint2
      - position: -0.07214330193511168
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.259007860608161
      - position: 0.2447272734407999
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.848029495042831
      - joint_name: panda_joint7
        position: -0.7681548177016118
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
max_velocity_scaling_factor: 0