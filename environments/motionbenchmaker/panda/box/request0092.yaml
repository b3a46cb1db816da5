allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 0.9861924867885533
        joint_name: panda_joint1
      - position: 1.7628
        joint_name: panda_joint2
      - position: -0.4787727164208787
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.171272118430914
      - joint_name: panda_joint5
        position: 1.223617606937949
      - position: 2.637322112785518
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -1.306698564069692
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]