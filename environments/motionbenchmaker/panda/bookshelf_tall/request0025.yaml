goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.315540670012469
      - position: -1.550570188134463
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.7810976705502312
      - position: -1.337610799949439
        joint_name: panda_joint4
      - position: 2.548725859888435
        joint_name: panda_joint5
      - position: 2.206964914514503
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -2.890453031367722
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
group_name: panda_arm
planner_id: BKPIECEGood