group_name: panda_arm
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60
max_velocity_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.497745445178053
      - joint_name: panda_joint2
        position: 1.72741716545856
      - joint_name: panda_joint3
        position: 1.898591947515092
      - position: -0.979038530113879
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -0.0566808808985892
      - joint_name: panda_joint6
        position: 3.74770376961651
      - position: 2.045982614990734
        joint_name: panda_joint7
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood