max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.651546805581864
        joint_name: panda_joint1
      - position: 1.317596787792372
        joint_name: panda_joint2
      - position: -1.172593343972029
        joint_name: panda_joint3
      - position: -1.154422674855151
        joint_name: panda_joint4
      - position: -2.523265610287954
        joint_name: panda_joint5
      - position: 2.854305510532436
        joint_name: panda_joint6
      - position: 1.320149681308398
        joint_name: panda_joint7
planner_id: BKPIECEGood
group_name: panda_arm
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
max_acceleration_scaling_factor: 0