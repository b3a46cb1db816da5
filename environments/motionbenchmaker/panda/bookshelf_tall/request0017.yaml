allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_velocity_scaling_factor: 0
group_name: panda_arm
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.810992597233111
      - joint_name: panda_joint2
        position: -0.6590138274944211
      - joint_name: panda_joint3
        position: 2.541764819198104
      - joint_name: panda_joint4
        position: -0.9365183617005152
      - position: 0.2881426614894415
        joint_name: panda_joint5
      - position: 3.077037169113942
        joint_name: panda_joint6
      - position: -2.291946389618465
        joint_name: panda_joint7